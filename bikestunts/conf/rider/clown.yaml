# The unicycle's clown (paper, figure 11): the same de Leva (1996) model as
# the adult with its own parameters, a little shorter and lighter, in clown
# colours (our choice; the paper gives no figures). A task sets its own row
# of Table 4 (conf/task/unicycle.yaml), as for the adult.
kind: adult
height: 1.70                  # m
mass: 65.0                    # kg
torque_limits:                # N m, Table 4, balance and steering (flat)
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
skin_color: [0.97, 0.95, 0.93, 1.0]    # white face paint
shirt_color: [0.98, 0.80, 0.10, 1.0]   # yellow
shorts_color: [0.45, 0.20, 0.70, 1.0]  # purple
shoe_color: [0.85, 0.10, 0.10, 1.0]    # red
