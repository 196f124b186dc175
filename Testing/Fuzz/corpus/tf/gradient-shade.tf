opacity 0 0   # a comment
opacity 100 0.8
gradient 0 0
gradient 100 1
unit-distance 2.5
shade on
ambient 0.1
diffuse 0.9
specular 0.5
specular-power 64
