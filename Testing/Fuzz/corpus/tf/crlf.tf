opacity 0 0
opacity 1e3 1

