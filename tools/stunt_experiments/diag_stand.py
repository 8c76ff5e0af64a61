import numpy as np
from common import *
cfg = compose_cfg('pivot')
task, ph = rollout.build(cfg)
bal = Balance()
start_episode(task, ph, 0); bal.reset()
m = ph.model
for k in range(300):
  a = np.zeros(4); a[0] = bal(ph)
  step(task, ph, a)
  if k % 10 == 0 or task.fallen:
    pel = ph.named.data.xpos['rider/pelvis']; fr = ph.named.data.xpos['bike/frame']
    print(f"t={task.context.time:.2f} roll={ph.roll():.3f} pitch={ph.pitch():.3f} pelvis_rel={np.round(states_lib.pelvis_position(ph)-task.context.pelvis0,3)} pelvis_z={pel[2]:.3f} hr={states_lib.tire_height(ph,'rear_wheel'):.3f} v={ph.rear_wheel_speed():.2f} gap={task.control.attachment_error():.4f}")
  if task.fallen:
    d = ph.data.ptr
    for g1, g2 in d.contact.geom[:d.ncon].tolist():
      print('contact', m.id2name(g1, 'geom'), m.id2name(g2, 'geom'))
    break
