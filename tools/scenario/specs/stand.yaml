# Standing on the board for 20 s (the built-in scenario `stand`).
name: stand
duration: 20
ride: false
