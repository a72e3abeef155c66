include: huygens.yaml
name: huygens_rk4
integrator: {method: rk4, step: 1 ms}
