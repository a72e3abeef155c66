# Titan as in examples/huygens (same data files): 2575 km sphere, rotating, J2; the HASI
# atmosphere (Dragonfly arrives in the Huygens season, paper §III.D) with pressure from the
# temperature and the (dispersible) density by the Van der Waals form, paper eq. 1; the DWE
# zonal wind (clamped to its 144 km value above the profile).
planet: {catalog: titan, radius: 2575 km, rotation: true, gravity: {model: j2}}
atmosphere:
  model: table
  file: ../../data/titan/hasi_atmosphere.csv
  molar_mass: 0.0278 kg/mol
  gamma: 1.40
  equation_of_state: van_der_waals
  scale: {density: 1.0}
wind:
  model: table
  file: ../../data/titan/dwe_zonal_wind.csv
  components: zonal
  columns: {altitude: altitude_hasi}
