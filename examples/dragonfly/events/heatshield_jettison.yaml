# Timer, 120 s after main deploy (paper §II). The heat shield (ASSUMED 700 kg for both masses)
# leaves without a body of its own; the vehicle flies on as backshell + stowed lander.
name: heatshield_jettison
when: {after_event: main_deploy, delay: 120 s}
actions:
  - {jettison: {body: vehicle, mass: 700 kg}}
  - {set_configuration: {body: vehicle, configuration: stowed}}
