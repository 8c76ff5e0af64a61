import sys, time, json, yaml, numpy as np
sys.path.insert(0, '/tmp/stunts')
import cmarun, endo_stunt

def main():
  out = sys.argv[1]; seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
  pop, gens, K, sigma = 16, 30, 4, 0.4
  kw = json.loads(sys.argv[3]) if len(sys.argv) > 3 else {}
  cfg = endo_stunt.make_cfg(**kw)
  val_seeds = list(range(10**6, 10**6 + 12))
  logf = open(f'{out}/train.log', 'w')
  def log(s): print(s, flush=True); logf.write(s + '\n'); logf.flush()
  log(json.dumps(dict(pop=pop, gens=gens, K=K, sigma=sigma, seed=seed, t_trigger=endo_stunt.T_TRIGGER, lift_h=endo_stunt.LIFT_H, kw=kw)))
  yaml.safe_dump(cfg, open(f'{out}/config.yaml', 'w'))
  theta, val, wall = cmarun.train('endo_stunt', cfg, endo_stunt.X0, sigma, pop, gens, K, seed, out, val_seeds, log=log, patience=5)
  log(f'done best_val {val:.3f} wall {wall:.1f}s')
  np.save(f'{out}/best_theta.npy', theta)

if __name__ == '__main__':
  main()
