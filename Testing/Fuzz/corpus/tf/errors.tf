opacity 0 0
color 0 1 1
opacity 10 abc
foo 1
shade maybe
specular-power 200
