#!/usr/bin/python3
"""Does a trained policy brake at red lights, and what does it read? Loads a `sumodrive train`
checkpoint (its parameters map onto scripts/bench/roach_net_pytorch.py's RoachPolicy) and runs it
on a recorded driving dataset with the checkpoint's BEV geometry (e.g. `collect --agent
autopilot` with the policy's config; the dataset's own expert labels are the reference). Reports,
for the mean of the acc Beta (< 0 = brake), the share of braking frames among: moving (> 1 m/s)
frames affected by a red light, slow ones affected by a red light, and free moving frames where
the autopilot accelerates; once with the recorded measurements and once with the last applied
action replaced (zero, throttle 0.5, full brake: does the policy copy its previous action?);
then the mean acc at moving red frames with the stop-line planes (11-14) blanked. A policy
trained with `observation.previous_action: false` saw zeros there: read its `previous_zero` line.
  /usr/bin/python3 scripts/bench/policy_red_light_probe.py CKPT DATASET_DIR
Prints one JSON line per measurement variant and one for the blanked planes.
"""
import glob, json, os, sys
import h5py, numpy as np, torch
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from roach_net_pytorch import RoachPolicy

STOP_PLANES = slice(11, 15)

def load_policy(path, channels, size, measurements):
    params = {k[len('model.'):]: v for k, v in torch.jit.load(path).named_parameters() if k.startswith('model.')}
    net = RoachPolicy(channels, size, measurements)
    net.load_state_dict(params)
    return net.eval()

def load_frames(folder):
    files = sorted(glob.glob(os.path.join(folder, '*.h5')))
    if not files:
        print(f'policy_red_light_probe.py: no episode_*.h5 in {folder}', file=sys.stderr); sys.exit(2)
    cols = {k: [] for k in ('bev', 'measurements', 'red_light', 'speed', 'expert_action')}
    for f in files:
        with h5py.File(f, 'r') as h:
            for k in cols: cols[k].append(h[k][:])
    return {k: np.concatenate(v) for k, v in cols.items()}

def mean_acc(net, bev, meas):
    out = []
    with torch.no_grad():
        for i in range(0, len(bev), 256):
            a, b, _ = net(torch.from_numpy(bev[i:i + 256]), torch.from_numpy(meas[i:i + 256]))
            out.append((a[:, 0] / (a[:, 0] + b[:, 0]) * 2 - 1).numpy())
    return np.concatenate(out)

def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr); sys.exit(2)
    torch.set_num_threads(1)
    d = load_frames(sys.argv[2])
    bev, meas, ex = d['bev'], d['measurements'].astype(np.float32), d['expert_action']
    net = load_policy(sys.argv[1], bev.shape[1], bev.shape[2], meas.shape[1])
    sets = {'red_moving': (d['red_light'] == 1) & (d['speed'] > 1), 'red_slow': (d['red_light'] == 1) & (d['speed'] <= 1),
            'free_moving': (d['red_light'] == 0) & (d['speed'] > 1) & (ex[:, 0] > 0.2)}
    for name, prev in [('recorded', None), ('previous_zero', [0, 0, 0]), ('previous_throttle', [0.5, 0, 0]),
                       ('previous_brake', [0, 0, 1])]:
        m = meas.copy()
        if prev is not None: m[:, 0:3] = prev
        acc = mean_acc(net, bev, m)
        print(json.dumps({'measurements': name, **{k: {'frames': int(s.sum()), 'policy_brakes': round(float((acc[s] < 0).mean()), 3),
                                                         'autopilot_brakes': round(float((ex[s, 0] < 0).mean()), 3),
                                                         'policy_mean_acc': round(float(acc[s].mean()), 3),
                                                         'autopilot_mean_acc': round(float(ex[s, 0].mean()), 3)}
                                                     for k, s in sets.items()}}))
    s = sets['red_moving']
    blank = bev.copy(); blank[:, STOP_PLANES] = 0
    print(json.dumps({'red_moving_mean_acc': round(float(mean_acc(net, bev, meas)[s].mean()), 3),
                      'with_stop_planes_blanked': round(float(mean_acc(net, blank, meas)[s].mean()), 3)}))

if __name__ == '__main__':
    main()
