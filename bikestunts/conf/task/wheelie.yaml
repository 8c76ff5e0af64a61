# @package _global_
# Wheelie (balance-driven): balance on the rear wheel at the desired pitch
# with pedalling and a sideways lean of the upper body.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, wheelie (N m; the rest as in task_base), but
    wrist: 10.0    # the knees: with the paper's 100 N m our legs cannot
    elbow: 100.0   # pedal the BMX's front wheel up (10 cm at most, full
    scapula: 100.0 # pedalling for 0.3-0.8 s); with the 500 N m of the other
    shoulder: 150.0  # adult rows, 0.57 m (docs/stunts.md, wheelie)
    knee: 500.0
    ankle: 60.0

task:
  name: wheelie
  states: [roll, roll_rate, pitch, pitch_rate, pitch_error, rear_wheel_speed, torso_coronal, torso_coronal_rate]
  actions: [rear_accel, torso_coronal_rate]
  # The desired pitch is the balance pitch: at 0.5 rad the centre of mass
  # is above the rear contact (0.53 rad at rest). Below it, holding the
  # pitch takes a steady acceleration (1.35 m/s^2 at the earlier 0.35 rad),
  # and the wheel-speed target's 12 m/s bound ends every wheelie within
  # about 7 s. The speed term pays for keeping the speed, so that the
  # search finds the pitch that holds it. The roll term pays for lateral
  # balance before a fall: without it the roll drifts to the limit in
  # about a third of the episodes (docs/stunts.md, wheelie).
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}  # 5 a step at the pitch, 1.1 with the front down
    - {term: inverse, state: rear_wheel_speed_error, weight: 1.0, eps: 0.5}
    - {term: inverse, state: roll, weight: 0.5, eps: 0.1}  # 5 a step upright, 1.25 at 0.3 rad
  initial: {speed: 3.0, speed_noise: 0.3, roll_noise: 0.02, roll_rate_noise: 0.2}
  horizon: 1200          # 12 s: the lift, then 10 s up
  commands:
    pitch: {kind: constant, value: 0.5}
    rear_wheel_speed: {kind: constant, value: 4.0}
  success:               # front wheel up 10 s without a fall
    at_least: {front_up_s: 10.0}
