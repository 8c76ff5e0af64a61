# Steer toward the fall (handlebar from roll and roll rate), pedal to speed.
_target_: bikestunts.framework.rider.controllers.BalancePD
speed: ${speed}       # target speed: the ride's speed
roll_gain: 3.0
roll_rate_gain: 0.8
max_handlebar: 0.5
seated: true
