# @package _global_
# endo_lift_high with CMA: the settings of endo_lift's lift spline.
defaults:
  - endo_lift_cma
