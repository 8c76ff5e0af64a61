import sys, time, json, yaml, numpy as np
sys.path.insert(0, '/tmp/stunts')
import cmarun, curb_stunt

def main():
  out = sys.argv[1]; seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
  pop, gens, K, sigma = 16, 30, 4, 0.4
  cfg = curb_stunt.make_cfg()
  val_seeds = list(range(10**6, 10**6 + 12))
  logf = open(f'{out}/train.log', 'w')
  def log(s): print(s, flush=True); logf.write(s + '\n'); logf.flush()
  log(json.dumps(dict(pop=pop, gens=gens, K=K, sigma=sigma, seed=seed, trigger_d=curb_stunt.TRIGGER_D, lift_h=curb_stunt.LIFT_H)))
  yaml.safe_dump(cfg, open(f'{out}/config.yaml', 'w'))
  theta, val, wall = cmarun.train('curb_stunt', cfg, curb_stunt.X0, sigma, pop, gens, K, seed, out, val_seeds, log=log, patience=5)
  log(f'done best_val {val:.3f} wall {wall:.1f}s')
  np.save(f'{out}/best_theta.npy', theta)

if __name__ == '__main__':
  main()
