<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- The standard volume representation for image data with its mapper
         replaced by vtkDirectionalOcclusionVolumeMapper. It inherits every
         property of UniformGridVolumeRepresentation; the extension below
         shares them with the standard "Volume" representation, so the colour
         and opacity maps, gradient opacity, shading and cropping drive both. -->
    <RepresentationProxy name="DirectionalOcclusionVolumeRepresentation"
                         class="vtkDirectionalOcclusionRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="Volume rendering with directional occlusion shading.">
        Volume rendering of image data with slice-based directional occlusion
        (Schott et al. 2009): each sample is darkened by the material in a cone
        between it and the viewer. Colour and opacity maps, gradient opacity,
        shading and cropping are those of the Volume representation. With
        several MPI ranks the pieces are gathered onto rank 0, which renders
        the whole volume.
      </Documentation>

      <IntVectorProperty name="DirectionalOcclusion"
                         label="Directional Occlusion"
                         command="SetDirectionalOcclusion"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Darken each sample by the occlusion of the material in a cone toward
          the viewer. Off gives plain emission-absorption compositing.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConeAngle"
                            label="Cone Angle"
                            command="SetConeAngle"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0" max="89" />
        <Documentation>
          Half-angle of the occlusion cone, in degrees (0 to 89). Larger angles
          gather occlusion from farther to the side and give softer, darker
          shading.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ShadowingLights"
                         label="Shadowing Lights"
                         command="SetShadowingLights"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="-1" max="6" />
        <Documentation>
          How many of the view's lights cast directional occlusion toward
          themselves, in the renderer's order: with the Light Kit on, its key,
          fill, head and back lights first, then the lights of the Light
          Inspector. 0 (default): none, the occlusion toward the viewer only;
          -1: all. The head light keeps the viewer's cone; at most four other
          lights get shadows of their own.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="LightConeAngle"
                            label="Light Cone Angle"
                            command="SetLightConeAngle"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0" max="60" />
        <Documentation>
          Half-angle, in degrees (0 to 60), of the cone toward each shadowing
          light: 0 gives hard shadows, larger angles softer ones.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="DOBlendMode"
                         label="Blend Mode"
                         command="SetBlendMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Composite" value="0" />
          <Entry text="Maximum Intensity" value="1" />
          <Entry text="Minimum Intensity" value="2" />
          <Entry text="Average Intensity" value="3" />
          <Entry text="Additive" value="4" />
          <Entry text="Isosurface" value="5" />
          <Entry text="Slice" value="6" />
        </EnumerationDomain>
        <Documentation>
          How samples along each ray combine, as for the Volume
          representation: Composite (emission and absorption, with directional
          occlusion), Maximum / Minimum / Average Intensity, Additive,
          Isosurface (the Isosurface Values, with directional occlusion) or
          Slice (the volume on the Slice Type plane), following
          vtkVolumeMapper's blend modes. The Volume representation's Blend
          Mode (in ParaView 5.11 only Composite, Isosurface and Slice) sets it
          too when changed.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OcclusionMode"
                         label="Occlusion Mode"
                         command="SetOcclusionMode"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry text="Disk Blur" value="0" />
          <Entry text="Straight Lines" value="1" />
        </EnumerationDomain>
        <Documentation>
          Straight Lines (default): one transmittance per cone direction along
          straight lines, which converges to the model. Disk Blur: Schott's
          recursive blur of the occlusion buffer by a disk kernel from slice
          to slice (faster by a little, biased).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="KernelSamples"
                         label="Kernel Samples"
                         command="SetKernelSamples"
                         number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Taps of the disk blur kernel (Disk Blur), or number of cone directions
          (Straight Lines: rounded to a multiple of 4, at most 16). More taps
          give smoother occlusion at a higher cost.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DOSampleDistance"
                            label="Sample Distance"
                            command="SetSampleDistance"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          World-space distance between the view-aligned slices. 0 derives it
          from the smallest voxel spacing. Smaller values are slower and
          smoother.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="DistributeVolume"
                         label="Distribute Volume"
                         command="SetDistributeVolume"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Under MPI (pvbatch, pvserver with several ranks): each rank draws its
          own piece and the occlusion is shared across the pieces, where the
          settings allow it (straight lines, no shadowing lights, composite
          blending; or directional occlusion off). Off, and for the other
          settings, every piece is gathered onto rank 0, which draws it all.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="TextureMemoryLimit"
                         label="Texture Memory Limit (MiB)"
                         command="SetTextureMemoryLimit"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="1048576" />
        <Documentation>
          Most GPU texture memory, in MiB, the volume may take on one rank;
          a volume (or piece) that needs more is refused with an error. 0: no
          limit.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseClipPlane1"
                         label="Clip Plane 1"
                         command="SetUseClipPlane1"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Clip the volume with the first plane: the half-space the plane's
          normal points into is kept.
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="ClipPlane1"
                     label="Clip Plane 1 Parameters"
                     command="SetClipPlane1">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions" />
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane" />
        </ProxyListDomain>
        <Documentation>
          Origin and normal (world coordinates) of the first clipping plane.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseClipPlane1"
                                   value="1" />
        </Hints>
      </ProxyProperty>

      <IntVectorProperty name="UseClipPlane2"
                         label="Clip Plane 2"
                         command="SetUseClipPlane2"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Clip the volume with the second plane as well (both planes keep the
          side their normal points into).
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="ClipPlane2"
                     label="Clip Plane 2 Parameters"
                     command="SetClipPlane2">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions" />
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane" />
        </ProxyListDomain>
        <Documentation>
          Origin and normal (world coordinates) of the second clipping plane.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseClipPlane2"
                                   value="1" />
        </Hints>
      </ProxyProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "Directional Occlusion" to the representation types of image data.
      </Documentation>
      <RepresentationType subproxy="DirectionalOcclusionRepresentation"
                          text="Directional Occlusion" />
      <SubProxy>
        <Proxy name="DirectionalOcclusionRepresentation"
               proxygroup="representations"
               proxyname="DirectionalOcclusionVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
          <!-- A proxy property with a proxy list: not carried over by the
               sharing; exposed as DOSliceFunction instead. -->
          <Exception name="SliceFunction" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Directional Occlusion">
            <Property name="DOBlendMode" />
            <Property name="SliceFunction" exposed_name="DOSliceFunction" />
            <Property name="DirectionalOcclusion" />
            <Property name="ConeAngle" />
            <Property name="ShadowingLights" />
            <Property name="LightConeAngle" />
            <Property name="OcclusionMode" />
            <Property name="KernelSamples" />
            <Property name="DOSampleDistance" />
            <Property name="DistributeVolume" />
            <Property name="TextureMemoryLimit" />
            <Property name="UseClipPlane1" />
            <Property name="ClipPlane1" />
            <Property name="UseClipPlane2" />
            <Property name="ClipPlane2" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Directional Occlusion" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
