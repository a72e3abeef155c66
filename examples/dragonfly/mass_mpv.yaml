# Maximum possible value (paper §I): 2600 kg at entry. Inertia ASSUMED as for the CBE (same
# radii of gyration, 1.0 m and 0.85 m).
mass: 2600 kg
inertia: {xx: 2600 kg*m^2, yy: 1878.5 kg*m^2, zz: 1878.5 kg*m^2}
