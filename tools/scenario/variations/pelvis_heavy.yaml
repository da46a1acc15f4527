# Held out: the pelvis 20 % heavier (a payload), everything else as modelled.
body_mass_scale: {pelvis: 1.2}
