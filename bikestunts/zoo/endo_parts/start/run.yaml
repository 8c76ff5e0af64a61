task:
  actions:
  - steer_rate
  - front_brake
  - torso_coronal_rate
  name: endo_parts/start
  states:
  - handlebar
  - roll
  - roll_rate
  - pitch
  - pitch_rate
  - pitch_error
  - front_wheel_speed
  - torso_coronal
  - torso_coronal_rate
