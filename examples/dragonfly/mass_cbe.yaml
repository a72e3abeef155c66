# Current best estimate (paper §I): 2309 kg at entry. Inertia ASSUMED: radii of gyration
# 1.0 m (roll) and 0.85 m (pitch, yaw).
mass: 2309 kg
inertia: {xx: 2309 kg*m^2, yy: 1668 kg*m^2, zz: 1668 kg*m^2}
