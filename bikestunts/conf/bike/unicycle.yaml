# 20" freestyle unicycle. Mass properties are sums of component masses
# (tools/derive_bicycle_params.py, docs/bicycles.md). Without rider. The
# single wheel is `rear_wheel`; there is no fork, front wheel or handlebar.
name: unicycle
wheelbase: 0.0
trail: 0.0
steer_range_deg: null
rear_wheel:
  radius: 0.25                # 20 x 1.95" on a 406 mm rim
  mass: 2.02
  inertia: [0.0314, 0.0619]
  tire_width: 0.03            # paper, footnote 3
  tire_shape: cylinder
front_wheel: null
fork: null
frame:                        # legs, crown, bearing holders, post, saddle
  mass: 1.75
  com: [0.0, 0.629]
  inertia: [0.1112, 0.1098, 0.0014, 0.0]
drive:
  kind: direct
  wheel: rear
  crank_length: 0.114         # usual 20" freestyle crank
  pedal_offset: 0.085
  crank_mass: 0.8
  crank_inertia: 0.0069
brake_torque: {front: 0.0, rear: 0.0}   # freestyle unicycles have no brake
seat: [0.0, 0.94]             # saddle-to-low-pedal ~ 0.80 m inseam
grips: null
frame_color: [0.85, 0.65, 0.1, 1.0]    # yellow
