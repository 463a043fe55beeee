#!/usr/bin/python3
"""How many minibatch steps does behaviour cloning of ROACH's network need before it brakes for
red lights? Trains scripts/bench/roach_net_pytorch.py's RoachPolicy on a driving dataset's
expert actions (BEV max-pooled 192 -> 96 px, the ppo_cpu geometry), Beta NLL, Adam, and reports
on the validation episodes after K steps: the share of red-light frames (moving, > 1 m/s) where
the policy's mean acc brakes (< 0) against the autopilot's, and of free frames where it drives.
The measurement vector's last applied throttle, steer and brake are zeroed: they are the
autopilot's own actions in the dataset, which cloning would copy (with them, 500 steps already
brake at 93 % of the red-light frames).
  MALLOC_MMAP_THRESHOLD_=536870912 MALLOC_TRIM_THRESHOLD_=1073741824 OMP_WAIT_POLICY=PASSIVE \
    /usr/bin/python3 scripts/bench/bc_red_light_probe.py --data /tmp/ds_hour --steps 4000 --frames 16000 \
    --report 250,500,1000,2000,4000
Prints one JSON line per reported step.
"""
import argparse, glob, json, os, sys, time
import h5py, numpy as np, torch
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from roach_net_pytorch import RoachPolicy, log_prob

def bad_input(msg):
    print(f'bc_red_light_probe.py: {msg}', file=sys.stderr)
    sys.exit(2)

def load(files, limit):
    bev, meas, act, red, spd = [], [], [], [], []
    for f in files:
        with h5py.File(f, 'r') as h:
            n = h['bev'].shape[0]
            for s in range(0, n, 256):
                b = torch.from_numpy(h['bev'][s:s + 256])
                bev.append(torch.nn.functional.max_pool2d(b.float(), 2).to(torch.uint8))
            meas.append(h['measurements'][:]); act.append(h['expert_action'][:])
            red.append(h['red_light'][:]); spd.append(h['speed'][:])
        if sum(x.shape[0] for x in bev) >= limit: break
    m = torch.from_numpy(np.concatenate(meas))[:limit]
    m[:, 0:3] = 0  # the last tick's applied throttle, steer, brake: the autopilot's own, which BC would copy
    return (torch.cat(bev)[:limit], m,
            torch.from_numpy(np.concatenate(act))[:limit], np.concatenate(red)[:limit], np.concatenate(spd)[:limit])

def evaluate(net, v):
    bev, meas, act, red, spd = v
    with torch.no_grad():
        outs = [net(bev[i:i + 512], meas[i:i + 512]) for i in range(0, len(bev), 512)]
        a = torch.cat([o[0] for o in outs]); b = torch.cat([o[1] for o in outs])
        nll = -log_prob(a, b, (act + 1) / 2).sum(1).mean().item()
        acc = (a[:, 0] / (a[:, 0] + b[:, 0]) * 2 - 1).numpy()
    ex = act[:, 0].numpy()
    r = (red == 1) & (spd > 1.0); free = (red == 0) & (ex > 0.2)
    return {'nll': round(nll, 3), 'red_frames': int(r.sum()), 'policy_brakes_at_red': round(float((acc[r] < 0).mean()), 3),
            'autopilot_brakes_at_red': round(float((ex[r] < 0).mean()), 3),
            'red_frames_all': int((red == 1).sum()), 'policy_brakes_at_red_all': round(float((acc[red == 1] < 0).mean()), 3),
            'autopilot_brakes_at_red_all': round(float((ex[red == 1] < 0).mean()), 3),
            'policy_drives_when_free': round(float((acc[free] > 0).mean()), 3)}

def main():
    ap = argparse.ArgumentParser(); ap.add_argument('--data', required=True); ap.add_argument('--steps', type=int, default=8000)
    ap.add_argument('--batch', type=int, default=256); ap.add_argument('--lr', type=float, default=2e-4)
    ap.add_argument('--frames', type=int, default=16000); ap.add_argument('--threads', type=int, default=2)
    ap.add_argument('--report', default='500,1000,2000,4000,8000,16000')
    a = ap.parse_args(); torch.set_num_threads(a.threads); torch.manual_seed(0); rng = np.random.default_rng(0)
    files = sorted(glob.glob(a.data + '/episode_*.h5'))
    if not files:
        bad_input(f'--data {a.data}: no episode_*.h5 (expected a `sumodrive collect` folder)')
    for name in ('steps', 'batch', 'frames', 'threads'):
        if getattr(a, name) <= 0:
            bad_input(f'--{name} must be positive, got {getattr(a, name)}')
    split = {f: h5py.File(f, 'r').attrs['split'] for f in files}
    tr = load([f for f in files if split[f] == 'train'], a.frames)
    va = load([f for f in files if split[f] != 'train'], 4000)
    print(f'train {len(tr[0])} frames, val {len(va[0])} ({int(((va[3]==1)&(va[4]>1)).sum())} moving red-light frames)', file=sys.stderr, flush=True)
    net = RoachPolicy(15, 96, 6, init_concentration=2.0); opt = torch.optim.Adam(net.parameters(), lr=a.lr)
    marks = {int(x) for x in a.report.split(',')}; t0 = time.time(); n = len(tr[0])
    for step in range(1, a.steps + 1):
        idx = torch.from_numpy(rng.integers(0, n, a.batch))
        al, be, _ = net(tr[0][idx], tr[1][idx])
        loss = -log_prob(al, be, (tr[2][idx] + 1) / 2).sum(1).mean()
        opt.zero_grad(); loss.backward(); torch.nn.utils.clip_grad_norm_(net.parameters(), 0.5); opt.step()
        if step in marks or step == a.steps:
            print(json.dumps({'step': step, 'samples': step * a.batch, 'wall_s': round(time.time() - t0), 'train_nll': round(loss.item(), 3), **evaluate(net, va)}), flush=True)

main()
