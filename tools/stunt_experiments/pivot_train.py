import sys, time, json, yaml, numpy as np
sys.path.insert(0, '/tmp/stunts')
import cmarun, pivot_stunt

def main():
  out = sys.argv[1]; seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
  pop, gens, K, sigma = 24, 60, 4, 0.4
  kw = json.loads(sys.argv[3]) if len(sys.argv) > 3 else {}
  cfg = pivot_stunt.make_cfg(**kw)
  val_seeds = list(range(10**6, 10**6 + 12))
  logf = open(f'{out}/train.log', 'w')
  def log(s): print(s, flush=True); logf.write(s + '\n'); logf.flush()
  log(json.dumps(dict(pop=pop, gens=gens, K=K, sigma=sigma, seed=seed, t_trigger=pivot_stunt.T_TRIGGER, pivot_h=pivot_stunt.PIVOT_H, kw=kw)))
  yaml.safe_dump(cfg, open(f'{out}/config.yaml', 'w'))
  x0 = pivot_stunt.x0(cfg['stunt']['points'])
  if len(sys.argv) > 4:   # warm start: a previous theta, then x0's remaining entries; optional sigma
    prev = np.load(sys.argv[4]); x0[:len(prev)] = prev
    if len(sys.argv) > 5: sigma = float(sys.argv[5])
  log('x0 ' + json.dumps(np.round(x0, 3).tolist()) + f' sigma {sigma}')
  theta, val, wall = cmarun.train('pivot_stunt', cfg, x0, sigma, pop, gens, K, seed, out, val_seeds, log=log, patience=None, time_limit=10 * 60)
  log(f'done best_val {val:.3f} wall {wall:.1f}s')
  np.save(f'{out}/best_theta.npy', theta)

if __name__ == '__main__':
  main()
