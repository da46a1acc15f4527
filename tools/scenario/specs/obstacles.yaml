# The paper's obstacle course (Fig. 9): two 0.2 m spheres passed on the lobes x_d = +-0.3 sin(y - y_0) (eq. 25)
# from 0.2 m/s (built-in `obstacles`). Replace `path: paper_lobes` with `goal: [0, 8]` to have them planned around.
name: obstacles
duration: 40
initial: {speed: 0.2}
speed: 0.3
path: paper_lobes
obstacles: [[-0.1, 2.5, 0.2], [0.1, 5.5, 0.2]]   # world x, y, radius (m)
