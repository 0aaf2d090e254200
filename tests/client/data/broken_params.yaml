# A tracker parameter file with a misspelt key (murk-track's CLI test).
cable:
  max_widht: 0.3
