"""python stills.py <module> <theta.npy> <outdir> <seed> t1 t2 ... (times in s; also writes a trajectory log)"""
import sys, json, importlib, numpy as np, imageio
sys.path.insert(0, '/tmp/stunts')
from bikestunts.tasks import rollout
from bikestunts.framework.sim import render

def main():
  name, theta_path, outdir, seed = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
  times = [float(x) for x in sys.argv[5:]]
  mod = importlib.import_module(name)
  import os
  cfg = mod.make_cfg(**json.loads(os.environ.get('STUNT_KW', '{}')))
  task, ph = rollout.build(cfg, decorate=True)
  mod.setup(cfg, task, ph)
  theta = np.load(theta_path)
  shots, log = list(times), []
  def rec(task, ph, phase):
    t = task.context.time
    log.append(dict(t=round(t, 3), phase=phase, roll=ph.roll(), pitch=ph.pitch(), yaw=ph.yaw(),
                    front=ph.named.data.xpos['bike/front_wheel'].tolist(), rear=ph.named.data.xpos['bike/rear_wheel'].tolist()))
    while shots and t >= shots[0] - 1e-9:
      img = render.frame(ph, 480, 360)
      imageio.imwrite(f'{outdir}/{name}_seed{seed}_t{shots[0]:.2f}_{phase}.png', img)
      shots.pop(0)
  ret, m = mod.episode(task, ph, theta, seed, recorder=rec)
  json.dump(dict(ret=ret, metrics=m, log=log), open(f'{outdir}/{name}_seed{seed}_traj.json', 'w'), default=float)
  print(ret, m)

if __name__ == '__main__':
  main()
