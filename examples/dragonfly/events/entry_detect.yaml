# The IMU senses the atmosphere: arms the drogue gateway.
name: entry_detect
when: {sensed_acceleration_above: 1 gee}
