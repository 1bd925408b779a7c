"""GPU skinning and morphing equal the CPU's: the normal debug view of a shot posed in the vertex
shader against a shot of the same moment baked on the CPU (`export --bake-pose`, then a shot of
the baked file, which has no skin or morph targets left to deform), within the goldens'
threshold (YIQ PSNR 40 dB, `bumpview diff`), at three times of CesiumMan and AnimatedMorphCube.
The CPU path forced on the original file (BV_POSE_ON_CPU=1) must agree too, `--verbose` must name
the SKIN or MORPH variant only on the GPU path, and two times must differ (so the pose matters).

usage: gpu_pose_test.py BUMPVIEW ASSETS WORKDIR"""
import os
import re
import subprocess
import sys

THRESHOLD_DB = 40.0
CASES = [
    ('CesiumMan', 'CesiumMan/glTF-Binary/CesiumMan.glb', 'SKIN', [0.3, 1.0, 1.7]),
    ('AnimatedMorphCube', 'AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb', 'MORPH', [0.5, 1.25, 2.5]),
]
VIEW = ['--view', 'normal', '--size', '256x256', '--yaw', '30', '--pitch', '15']


def fail(message):
    print('FAIL: ' + message)
    sys.exit(1)


def run(args, env=None):
    done = subprocess.run(args, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        fail('%s exited %d: %s' % (' '.join(args), done.returncode, done.stderr.strip()))
    return done.stdout + done.stderr


def psnr(bumpview, a, b):
    done = subprocess.run([bumpview, 'diff', a, b], capture_output=True, text=True)
    match = re.search(r'PSNR (inf|[0-9.]+)', done.stdout + done.stderr)
    if not match:
        fail('bumpview diff %s %s printed no PSNR: %s' % (a, b, (done.stdout + done.stderr).strip()))
    return float(match.group(1))


def shoot(bumpview, asset, out, t=None, cpu=False):
    env = dict(os.environ)
    env.pop('BV_POSE_ON_CPU', None)
    if cpu:
        env['BV_POSE_ON_CPU'] = '1'
    args = [bumpview, 'shot', asset, '-o', out, '--verbose'] + VIEW + ([] if t is None else ['--time', repr(t)])
    return run(args, env)


def check_case(bumpview, assets, work, name, path, feature, times):
    asset = os.path.join(assets, path)
    shots = []
    for t in times:
        stem = os.path.join(work, '%s_%g' % (name, t))
        log = shoot(bumpview, asset, stem + '_gpu.png', t)
        if not re.search(r'built shader variant .*\b%s\b' % feature, log):
            fail('%s at %g: the GPU shot built no %s variant:\n%s' % (name, t, feature, log))
        cpu_log = shoot(bumpview, asset, stem + '_cpu.png', t, cpu=True)
        if re.search(r'built shader variant .*\b(SKIN|MORPH)\b', cpu_log):
            fail('%s at %g: BV_POSE_ON_CPU=1 still built a SKIN or MORPH variant' % (name, t))
        run([bumpview, 'export', asset, '--time', repr(t), '--bake-pose', '-o', stem + '_baked.glb'])
        shoot(bumpview, stem + '_baked.glb', stem + '_baked.png')
        baked, forced = psnr(bumpview, stem + '_gpu.png', stem + '_baked.png'), psnr(bumpview, stem + '_gpu.png', stem + '_cpu.png')
        print('%s t=%g: GPU vs baked %.2f dB, GPU vs CPU-posed %.2f dB' % (name, t, baked, forced))
        if baked < THRESHOLD_DB or forced < THRESHOLD_DB:
            fail('%s at %g: GPU pose differs from the CPU one (%.2f, %.2f dB < %g)' % (name, t, baked, forced, THRESHOLD_DB))
        shots.append(stem + '_gpu.png')
    apart = psnr(bumpview, shots[0], shots[1])
    print('%s: t=%g vs t=%g %.2f dB (must differ)' % (name, times[0], times[1], apart))
    if apart >= THRESHOLD_DB:
        fail('%s: the shots at %g and %g are alike (%.2f dB): the pose did not move the mesh' % (name, times[0], times[1], apart))


def main():
    bumpview, assets, work = sys.argv[1:4]
    if not os.path.isdir(assets):
        print('shared assets not found at %s; skipping' % assets)
        sys.exit(77)
    os.makedirs(work, exist_ok=True)
    for case in CASES:
        check_case(bumpview, assets, work, *case)
    print('ok')


if __name__ == '__main__':
    main()
