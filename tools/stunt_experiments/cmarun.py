"""CMA-ES over a stunt module's spline parameters, 2 spawn workers.

A stunt module defines: make_cfg() -> plain config dict; episode(task,
physics, theta, seed) -> (return, metrics dict); NUM_PARAMS, X0.
"""
import importlib, json, time, functools, os, sys, multiprocessing, pickle
import numpy as np
from concurrent.futures import ProcessPoolExecutor
from bikestunts.framework.search.algorithms import CmaSearch
from bikestunts.tasks import rollout

@functools.lru_cache(maxsize=2)
def _module(name, cfg_json):
  mod = importlib.import_module(name)
  cfg = json.loads(cfg_json)
  task, physics = rollout.build(cfg)
  mod.setup(cfg, task, physics)
  return mod, task, physics

def _eval(args):
  name, cfg_json, theta, seeds = args
  mod, task, physics = _module(name, cfg_json)
  rets, mets = [], []
  for s in seeds:
    r, m = mod.episode(task, physics, theta, s)
    rets.append(r); mets.append(m)
  return float(np.mean(rets)), mets

def train(name, cfg, x0, sigma0, pop, gens, K, seed, out, val_seeds, workers=2,
          options=None, log=print, time_limit=14 * 60, patience=None):
  cfg_json = json.dumps(cfg, sort_keys=True)
  os.makedirs(out, exist_ok=True)
  search = CmaSearch(x0, sigma0, seed, pop_size=pop, generations=gens, options=options)
  best_val, best_theta, hist = -np.inf, None, []
  best_succ = (-1.0, -np.inf)
  t0 = time.time()
  with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context('spawn')) as ex:
    while not search.done:
      cands = search.ask()
      seeds = rollout.episode_seeds(search.generation_seed, K)
      res = list(ex.map(_eval, [(name, cfg_json, c, seeds) for c in cands]))
      values = np.array([r[0] for r in res])
      search.tell(values)
      # validate the distribution mean and the generation's best on fixed seeds
      mean = np.asarray(search.es.mean, float)
      ib = int(np.argmax(values))
      vres = list(ex.map(_eval, [(name, cfg_json, th, val_seeds[i::2]) for th in (mean, cands[ib]) for i in range(2)]))
      vm = (vres[0][0] + vres[1][0]) / 2; vb = (vres[2][0] + vres[3][0]) / 2
      for v, th, ms in ((vm, mean, vres[0][1] + vres[1][1]), (vb, cands[ib], vres[2][1] + vres[3][1])):
        if v > best_val:
          best_val, best_theta = v, np.array(th)
          best_mets = ms
        sr = float(np.mean([m.get('success', 0) for m in ms]))
        if (sr, v) > best_succ:
          best_succ = (sr, v); np.save(os.path.join(out, 'best_succ_theta.npy'), np.array(th))
      el = time.time() - t0
      succ = np.mean([m.get('success', 0) for m in best_mets])
      hist.append(dict(gen=search.generation, best=float(values.max()), mean=float(values.mean()),
                       val_mean=vm, val_best=vb, best_val=best_val, best_val_success=float(succ), wall=el))
      log(f"gen {search.generation:3d} best {values.max():8.3f} mean {values.mean():8.3f} val(mean) {vm:8.3f} val(best) {vb:8.3f} best_val {best_val:8.3f} succ {succ:.2f} best_succ {best_succ[0]:.2f} sigma {search.es.sigma:.3f} wall {el:6.1f}s")
      np.save(os.path.join(out, 'best_theta.npy'), best_theta)
      json.dump(hist, open(os.path.join(out, 'history.json'), 'w'), indent=1)
      if el > time_limit:
        log('time limit'); break
      if os.path.exists(os.path.join(out, 'STOP')):
        log('stop file'); break
      if patience and len(hist) > patience and hist[-1]['best_val'] <= hist[-1 - patience]['best_val']:
        log('patience'); break
  return best_theta, best_val, time.time() - t0

def evaluate(name, cfg, theta, seeds, workers=2):
  cfg_json = json.dumps(cfg, sort_keys=True)
  chunks = [seeds[i::workers * 4] for i in range(workers * 4)]
  with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context('spawn')) as ex:
    res = list(ex.map(_eval, [(name, cfg_json, theta, c) for c in chunks]))
  mets = [m for r in res for m in r[1]]
  return mets
