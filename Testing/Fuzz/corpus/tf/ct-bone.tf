# ct-bone: opaque bone only
color -1024 0 0 0
color 150 0.75 0.55 0.40
color 400 0.95 0.88 0.75
color 3000 1 1 1
opacity -1024 0
opacity 150 0
opacity 350 0.5
opacity 3000 0.95
