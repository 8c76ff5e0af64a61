# High wheeler ("ordinary", penny-farthing), 51" front wheel for a 1.75 m
# rider, 16" rear wheel, pedals on the front hub. No measured data exist;
# mass properties are sums of component masses of a steel replica
# (tools/derive_bicycle_params.py, docs/bicycles.md). Bicycle without rider.
name: high_wheeler
wheelbase: 0.85
trail: 0.0569                 # no fork offset: r tan(lam)
steer_tilt_deg: 5.0
steer_range_deg: 70.0         # bars reach the rider's thighs
steer_damping: 0.0
rear_wheel:
  radius: 0.2
  mass: 1.4
  inertia: [0.0159, 0.0315]
  tire_width: 0.015           # paper, footnote 3
  tire_shape: cylinder
front_wheel:
  radius: 0.65
  mass: 6.2                   # crescent rim, solid rubber tire, 60 spokes
  inertia: [0.8052, 1.6048]
  tire_width: 0.015
  tire_shape: cylinder
frame:                        # backbone, rear fork, sprung saddle, step
  mass: 5.3
  com: [0.405, 1.003]
  inertia: [0.8634, 1.1809, 0.3194, -0.5136]
fork:                         # front fork, steering head, bars, spoon brake
  mass: 4.2
  com: [0.799, 1.208]
  inertia: [0.2669, 0.2408, 0.0329, 0.0187]
drive:
  kind: direct
  wheel: front
  crank_length: 0.13          # 5" (slotted cranks, 5-6")
  pedal_offset: 0.13
  crank_mass: 1.5             # forged cranks, rat-trap pedals
  crank_inertia: 0.0163
brake_torque: {front: 40.0, rear: 0.0}   # spoon on the front tire
seat: [0.62, 1.35]            # just behind and above the front wheel's top
grips: [0.80, 0.25, 1.45]       # at the hips, 15 cm ahead: an upright seat
frame_color: [0.08, 0.2, 0.12, 1.0]    # racing green
