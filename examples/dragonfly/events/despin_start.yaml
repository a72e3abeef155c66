# Timer after jettison: the lander is posed, rotors on, despin enabled (ASSUMED 30 s).
name: despin_start
when: {after_event: heatshield_jettison, delay: 30 s}
