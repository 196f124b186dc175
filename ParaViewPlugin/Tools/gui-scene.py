import os
from paraview.simple import *
LoadPlugin(os.environ['DOVR_PV_PLUGIN'], remote=False, ns=globals())
r = OpenDataFile(os.environ['DOVR_PV_DATA'])
RenameSource('cranium_ct.mhd', r)
v = GetActiveViewOrCreate('RenderView')
d = Show(r, v)
d.Representation = 'Directional Occlusion'
ColorBy(d, ('POINTS', 'MetaImage'))
lut = GetColorTransferFunction('MetaImage'); pwf = GetOpacityTransferFunction('MetaImage')
lut.ApplyPreset('Inferno (matplotlib)', True); lut.RescaleTransferFunction(-900.0, 700.0)
pwf.Points = [-1024.0, 0.0, 0.5, 0.0, -700.0, 0.0, 0.5, 0.0, -500.0, 0.3, 0.5, 0.0, -200.0, 0.3, 0.5, 0.0, -80.0, 0.0, 0.5, 0.0, 180.0, 0.0, 0.5, 0.0, 400.0, 0.6, 0.5, 0.0, 1200.0, 0.9, 0.5, 0.0, 3000.0, 0.95, 0.5, 0.0]
d.ScalarOpacityUnitDistance = 2.0
d.ConeAngle = 45
d.UseClipPlane1 = 1
b = r.GetDataInformation().GetBounds()
c = [0.5*(b[0]+b[1]), 0.5*(b[2]+b[3]), 0.5*(b[4]+b[5])]
d.ClipPlane1.Origin = [c[0]+20, c[1], c[2]]
d.ClipPlane1.Normal = [-1, 0, 0]
v.CameraFocalPoint = c
v.CameraPosition = [c[0]+300, c[1]-450, c[2]+120]
v.CameraViewUp = [0, 0, 1]
ResetCamera(v)
SetActiveSource(r)
Render(v)
