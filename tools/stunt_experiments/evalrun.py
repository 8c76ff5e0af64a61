"""python evalrun.py <module> <theta.npy> <out.json> [n] [cfg overrides as json]"""
import sys, json, importlib, time, numpy as np
sys.path.insert(0, '/tmp/stunts')
import cmarun

def main():
  name, theta_path, out = sys.argv[1:4]
  n = int(sys.argv[4]) if len(sys.argv) > 4 else 100
  kw = json.loads(sys.argv[5]) if len(sys.argv) > 5 else {}
  mod = importlib.import_module(name)
  cfg = mod.make_cfg(**kw)
  theta = np.load(theta_path)
  seeds = list(range(2_000_000, 2_000_000 + n))   # never used in training
  t0 = time.time()
  mets = cmarun.evaluate(name, cfg, theta, seeds)
  succ = np.mean([m['success'] for m in mets])
  summary = {'n': n, 'success_rate': float(succ), 'wall_s': time.time() - t0, 'cfg_kw': kw}
  keys = [k for k, v in mets[0].items() if isinstance(v, (int, float, np.floating)) and not isinstance(v, bool)]
  for k in mets[0]:
    vals = [m[k] for m in mets if m[k] is not None and not isinstance(m[k], (str, list, dict))]
    if vals:
      vals = np.array(vals, float)
      summary[k] = dict(mean=float(vals.mean()), min=float(vals.min()), max=float(vals.max()), count=len(vals))
  json.dump({'summary': summary, 'episodes': [{k: (None if v is None else (v if isinstance(v, (bool, str)) else float(v)) if not isinstance(v, (list, dict)) else v) for k, v in m.items()} for m in mets]}, open(out, 'w'), indent=1, default=float)
  print(json.dumps(summary, indent=1, default=float))

if __name__ == '__main__':
  main()
