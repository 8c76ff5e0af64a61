# Meijaard et al. (2007) benchmark bicycle, exact parameters
# (docs/reference/whipple-benchmark.md). MuJoCo axes: x forward, y left,
# z up, so heights are positive and the xz inertia products change sign.
# Knife-edge wheels (ellipsoids 2 mm wide), no drivetrain, no brakes.
name: whipple
wheelbase: 1.02
trail: 0.08
steer_tilt_deg: 18.0          # lambda = pi/10
steer_range_deg: null
steer_damping: 0.0
rear_wheel:
  radius: 0.3
  mass: 2.0
  inertia: [0.0603, 0.12]     # IRxx (= IRzz), IRyy
  tire_width: 0.002
  tire_shape: ellipsoid
front_wheel:
  radius: 0.35
  mass: 3.0
  inertia: [0.1405, 0.28]     # IFxx (= IFzz), IFyy
  tire_width: 0.002
  tire_shape: ellipsoid
frame:                        # B: rear frame with the rigid rider
  mass: 85.0
  com: [0.3, 0.9]
  inertia: [9.2, 11.0, 2.8, -2.4]
fork:                         # H: front fork and handlebar
  mass: 4.0
  com: [0.9, 0.7]
  inertia: [0.05892, 0.06, 0.00708, 0.00756]
drive:
  kind: none
brake_torque: {front: 0.0, rear: 0.0}
seat: [0.3, 1.0]
grips: [0.88, 0.22, 1.0]
contact:                      # validation tightens these (docs/validation.md)
  friction: 2.0
  solref: [-2.0e+4, -400.0]
  solimp: [0.95, 0.99, 0.001, 0.5, 2.0]
frame_color: [0.2, 0.4, 0.8, 1.0]
