# Standing, with a 10 N s push on the pelvis along world y at 10 s (the built-in scenario `push`).
name: push
duration: 20
ride: false
pushes: [[10, 0.1, 0, 100, 0]]   # start s, duration s, force N (world x, y, z)
