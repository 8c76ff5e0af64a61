# Adult male rider: de Leva (1996) segment parameters scaled to height and
# mass (bikestunts/framework/rider.py, docs/rider.md).
kind: adult
height: 1.75                  # m
mass: 70.0                    # kg
torque_limits:                # N m, Tan et al. 2014 Table 4, balance and steering (flat)
  wrist: 50.0
  elbow: 150.0
  scapula: 200.0
  shoulder: 550.0
  pelvis: 2000.0
  hip: 500.0
  knee: 500.0
  ankle: 500.0
servo_saturation: 0.25        # rad; kp = torque limit / this
damping_ratio: 1.0            # kv = 2 zeta sqrt(kp I_distal)
armature: 0.04                # kg m^2 per hinge (keeps the arms from ringing at 3 ms)
seated: true                  # initial state of rider_seat_weld
