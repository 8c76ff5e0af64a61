# 20" freestyle BMX. No measured BMX exists in the public bicycle data sets;
# geometry is a typical manufacturer geometry (20.75" top tube, 13.25"
# chainstay, 75.5 deg head angle, 11.6" BB height, 28 mm fork offset) and the
# mass properties are sums of component masses at their positions
# (tools/derive_bicycle_params.py, docs/bicycles.md). Bicycle without rider.
name: bmx
wheelbase: 0.99
trail: 0.038                  # (r sin(lam) - 0.028 offset) / cos(lam)
steer_tilt_deg: 14.5          # 75.5 deg head angle
steer_range_deg: null         # gyro/brake detangler: bars spin freely
steer_damping: 0.0
rear_wheel:
  radius: 0.26                # 20 x 2.25" on a 406 mm rim
  mass: 2.2
  inertia: [0.0377, 0.0742]
  tire_width: 0.03            # paper, footnote 3
  tire_shape: cylinder
front_wheel:
  radius: 0.26
  mass: 2.0
  inertia: [0.0373, 0.0741]
  tire_width: 0.03
  tire_shape: cylinder
frame:                        # chromoly frame, seat, chain, BB, rear U-brake
  mass: 3.6
  com: [0.354, 0.455]
  inertia: [0.1004, 0.3280, 0.2295, -0.0544]
fork:                         # fork, stem, 9" rise 29" bars, front brake
  mass: 2.45
  com: [0.863, 0.680]
  inertia: [0.1451, 0.1098, 0.0554, 0.0304]
drive:
  kind: chain
  wheel: rear
  gear_ratio: 2.7778          # 25/9
  crank_length: 0.175
  bottom_bracket: [0.335, 0.295]
  pedal_offset: 0.10
  crank_mass: 1.35            # 3-piece cranks, 25T sprocket, pedals
  crank_inertia: 0.0218
brake_torque: {front: 80.0, rear: 100.0}   # caliper front, U-brake rear
seat: [0.16, 0.79]            # low "slammed" seat; stunts are ridden standing
grips: [0.76, 0.33, 0.95]
frame_color: [0.5, 0.15, 0.7, 1.0]     # purple
