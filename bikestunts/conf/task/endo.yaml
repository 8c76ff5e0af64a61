# @package _global_
# The endo stunt (§6, Fig. 7): endo_balance's controller after the higher
# endo lift of zoo:endo_lift_high (the rear tire thrown to about 0.5 m, not
# 0.34 m). The higher the hand-over, the nearer the centre of mass is to
# over the front contact, and the less the brake must slow the bike to hold
# the pitch (docs/stunts.md, endo).
#   bikestunts-train task=endo
defaults:
  - /task/endo_balance

task:
  name: endo
  phases:
    - {replay: zoo:endo_lift_high, until: lift}
    - name: balance     # the pelvis stays where the lift left it
      end: {signal: rear_tire_height, below: 0.02, time: 10.0}
