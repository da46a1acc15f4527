# Held out: the pelvis' centre of mass 2 cm forward (pelvis x).
pelvis_com_offset: [0.02, 0, 0]
