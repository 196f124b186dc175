# CT head: a thin skin shell over opaque bone (Hounsfield units)
color   -1024  0.00 0.00 0.00
color    -600  0.80 0.55 0.42
color    -300  0.93 0.70 0.58
color     100  0.90 0.62 0.52
color     250  0.95 0.88 0.75
color    1000  1.00 0.98 0.92
color    3000  1.00 1.00 1.00
opacity -1024  0.0
opacity  -700  0.0
opacity  -500  0.3    # the air/skin partial-volume band
opacity  -200  0.3
opacity   -80  0.0    # fat and soft tissue clear
opacity   180  0.0
opacity   400  0.6    # bone
opacity  1200  0.9
opacity  3000  0.95
shade off
ambient 0.2
diffuse 0.8
specular 0.2
specular-power 15
