# Road (track/fixed-gear) bicycle: Bianchi Pista as measured by Moore (2012),
# `bicycleparameters` data set 'Pista' (bicycle without rider). Benchmark axes
# (y right, z down) converted to MuJoCo axes: z = -z_benchmark, Ixz changes
# sign. The crankset is taken out of the measured rear frame (it is its own
# body here). Derivations: tools/derive_bicycle_params.py, docs/bicycles.md.
name: road
wheelbase: 0.989              # w
trail: 0.062                  # c
steer_tilt_deg: 15.8          # lam = 0.2758 rad
steer_range_deg: 60.0         # drop bars reach the top tube near here
steer_damping: 0.0
rear_wheel:
  radius: 0.332               # rR
  mass: 1.4                   # mR
  inertia: [0.0552, 0.0764]   # IRxx, IRyy
  tire_width: 0.015           # paper, footnote 3
  tire_shape: cylinder
front_wheel:
  radius: 0.334               # rF
  mass: 1.6                   # mF
  inertia: [0.0553, 0.1062]   # IFxx, IFyy
  tire_width: 0.015
  tire_shape: cylinder
frame:                        # B (4.5 kg) minus the 0.8 kg crankset
  mass: 3.7
  com: [0.381, 0.520]
  inertia: [0.2511, 0.4368, 0.2493, -0.0518]
fork:                         # H: fork, stem, handlebar
  mass: 2.3
  com: [0.906, 0.733]
  inertia: [0.0980, 0.0692, 0.0396, 0.0044]
drive:
  kind: chain
  wheel: rear
  gear_ratio: 2.8235          # 48/17, a common track gear
  crank_length: 0.1725
  bottom_bracket: [0.391, 0.277]   # 55 mm BB drop, 395 mm chainstay
  pedal_offset: 0.09
  crank_mass: 0.8             # cranks, 48T chainring, pedals
  crank_inertia: 0.0138
brake_torque: {front: 150.0, rear: 120.0}   # dual-pivot rim calipers
seat: [0.200, 0.966]          # 715 mm BB-to-saddle at 74.5 deg (1.75 m rider)
grips: [0.93, 0.20, 0.93]     # brake hoods, 400 mm bar
frame_color: [0.45, 0.78, 0.72, 1.0]   # celeste
