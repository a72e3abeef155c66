# For the requirement "time to Mach 1.4 < 10 s" (paper Table 1), from drogue deploy.
name: mach_1p4
after: drogue_deploy
when: {mach_below: 1.4}
