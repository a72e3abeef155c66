# Pressure transducer (paper §III.H): the drogue is released and pulls out the main when the
# sensed pressure (truth + bias; the bias is dispersed per case) exceeds the deploy pressure.
# 112.5 kPa: about 5.0 km on the nominal HASI profile (ASSUMED, docs/dragonfly.md).
name: main_deploy
after: drogue_deploy
when: {pressure_above: 112.5 kPa, bias: 0 Pa}
actions: [{release: drogue}, {deploy: main}]
