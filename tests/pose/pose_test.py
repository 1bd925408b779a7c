"""Poses checked against the spec: `bumpview export --bake-pose` at several times against the
independent evaluation of gltf_reference.py (which shares no code with bumpview), orthonormal
frames after skinning and morphing (a generated asset with a mirrored joint), the default pose,
--frames, and bad animation data refused with a message naming the file.

usage: pose_test.py CASE BUMPVIEW ASSETS WORKDIR"""
import json
import math
import os
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gltf_reference as ref  # noqa: E402

TOLERANCE = 1e-5  # of the scene's size (the diagonal of its posed bounds)

ANIMATED = {
    'CesiumMan': 'CesiumMan/glTF-Binary/CesiumMan.glb',
    'SimpleSkin': 'SimpleSkin/glTF/SimpleSkin.gltf',
    'BoxAnimated': 'BoxAnimated/glTF-Binary/BoxAnimated.glb',
    'AnimatedMorphCube': 'AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb',
    'SimpleMorph': 'SimpleMorph/glTF/SimpleMorph.gltf',
    'InterpolationTest': 'InterpolationTest/glTF-Binary/InterpolationTest.glb',
    'AnimatedTriangle': 'AnimatedTriangle/glTF/AnimatedTriangle.gltf',
    'MorphPrimitivesTest': 'MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf',
    'RiggedSimple': 'RiggedSimple/glTF/RiggedSimple.gltf',
}


def fail(message):
    print('FAIL: ' + message)
    sys.exit(1)


def run(args, expect=0):
    done = subprocess.run(args, capture_output=True, text=True)
    if expect is not None and done.returncode != expect:
        fail('%s exited %d (expected %d): %s' % (' '.join(args), done.returncode, expect, done.stderr.strip()))
    return done


def export(bumpview, asset, out, t=None, animation=None):
    args = [bumpview, 'export', asset, '-o', out]
    if t is not None:
        args += ['--time', repr(t), '--bake-pose']
    if animation is not None:
        args += ['--animation', animation]
    run(args)
    return ref.Scene(out).draws()


def size_of(draws):
    lo = [min(p[i] for d in draws for p in d[3]) for i in range(3)]
    hi = [max(p[i] for d in draws for p in d[3]) for i in range(3)]
    return math.sqrt(sum((hi[i] - lo[i]) ** 2 for i in range(3))) or 1.0


def max_diff(a, b):
    return max((abs(x - y) for pa, pb in zip(a, b) for x, y in zip(pa, pb)), default=0.0)


def compare(name, t, baked, expected):
    """Each reference draw against the baked one of the same triangles that fits it best."""
    size = size_of(expected)
    worst, worst_normal = 0.0, 0.0
    left = list(baked)
    for mesh, primitive, node, positions, normals in expected:
        candidates = [d for d in left if len(d[3]) == len(positions)]
        if not candidates:
            fail('%s at t=%s: no baked draw for mesh %d primitive %d (node %d)' % (name, t, mesh, primitive, node))
        best = min(candidates, key=lambda d: max_diff(d[3], positions))
        left.remove(best)
        worst = max(worst, max_diff(best[3], positions) / size)
        if normals is not None and best[4] is not None:
            worst_normal = max(worst_normal, max_diff(best[4], normals))
    if worst > TOLERANCE:
        fail('%s at t=%s: positions differ by %.3g of the scene size (tolerance %g)' % (name, t, worst, TOLERANCE))
    if worst_normal > 1e-4:
        fail('%s at t=%s: normals differ by %.3g (tolerance 1e-4)' % (name, t, worst_normal))
    return worst, worst_normal


def key_times(scene):
    times = set()
    for animation in scene.doc.get('animations', []):
        for sampler in animation['samplers']:
            times.update(v[0] for v in scene.acc(sampler['input']))
    return sorted(times)


def times_for(scene):
    """Before the first key, exactly at keys, between keys, past the last key."""
    keys = key_times(scene)
    if not keys:
        return [None]
    between = [(a + b) / 2 for a, b in zip(keys, keys[1:])]
    picks = [None, keys[0] - 0.5, keys[0], keys[len(keys) // 2], keys[-1], keys[-1] + 1.0]
    picks += between[:: max(1, len(between) // 4)][:4]
    picks += [keys[0] + 0.3 * (keys[1] - keys[0])] if len(keys) > 1 else []
    return picks


def case_reference(bumpview, assets, work, names):
    for name in names:
        path = os.path.join(assets, ANIMATED[name])
        if not os.path.exists(path):
            print('SKIP: %s not at hand' % path)
            sys.exit(77)
        scene = ref.Scene(path)
        out = os.path.join(work, name + '.glb')
        worst = [0.0, 0.0]
        picks = times_for(scene)
        for t in picks:
            baked = export(bumpview, path, out, t)
            expected = scene.draws(t)
            w = compare(name, t, baked, expected)
            check_baked_frames('%s at t=%s' % (name, t), out)
            worst = [max(worst[0], w[0]), max(worst[1], w[1])]
        print('%s: %d times, positions within %.2g of the scene size, normals within %.2g' %
              (name, len(picks), worst[0], worst[1]))


def case_interpolation(bumpview, assets, work):
    """Each of InterpolationTest's nine animations alone: STEP, LINEAR and CUBICSPLINE on
    translation, rotation and scale, at a key, between keys and past the last key."""
    path = os.path.join(assets, ANIMATED['InterpolationTest'])
    if not os.path.exists(path):
        sys.exit(77)
    scene = ref.Scene(path)
    out = os.path.join(work, 'interpolation.glb')
    for a, animation in enumerate(scene.doc['animations']):
        keys = [v[0] for v in scene.acc(animation['samplers'][0]['input'])]
        picks = [keys[2], (keys[1] + keys[2]) / 2, keys[1] + 0.1 * (keys[2] - keys[1]), keys[-1] + 0.25]
        by_name = animation['name']
        for i, t in enumerate(picks):
            chosen = by_name if i % 2 == 0 else str(a)  # by name and by index
            baked = export(bumpview, path, out, t, chosen)
            expected = scene.draws(t, [a])
            compare('InterpolationTest "%s"' % by_name, t, baked, expected)
        # the pose must move with time, or the comparison above proves little
        poses = [[p for d in scene.draws(t, [a]) for p in d[3]] for t in picks]
        if all(max_diff(poses[0], p) == 0.0 for p in poses[1:]):
            fail('the reference does not move for %s' % by_name)
    print('InterpolationTest: 9 animations x 4 times match')


# ---- generated assets: a mirrored joint, a morph that moves normals and tangents --------------

def write_gltf(path, doc, blobs):
    data = b''.join(blobs)
    doc['buffers'] = [{'byteLength': len(data), 'uri': os.path.basename(path) + '.bin'}]
    open(path + '.bin', 'wb').write(data)
    open(path, 'w').write(json.dumps(doc))


def packed(values, fmt):
    return struct.pack('<%d%s' % (len(values), fmt), *values)


def frame_asset(path, mirror):
    """A grid of quads bent by two joints, the second scaled by (-1, 1, 1) when `mirror`, with
    NORMAL, TANGENT and a morph target with NORMAL and TANGENT deltas."""
    n = 6
    pos, nrm, tan, joints, weights, dpos, dnrm, dtan, idx, uv = [], [], [], [], [], [], [], [], [], []
    for j in range(n):
        for i in range(n):
            x, y = i / (n - 1), j / (n - 1)
            pos += [x, y, 0.0]
            nrm += [0.0, 0.0, 1.0]
            tan += [1.0, 0.0, 0.0, 1.0 if i % 2 else -1.0]
            joints += [0, 1, 0, 0]
            weights += [1.0 - x, x, 0.0, 0.0]
            dpos += [0.0, 0.0, 0.3 * x * y]
            dnrm += [0.4 * y, -0.3 * x, 0.0]
            dtan += [0.0, 0.2, 0.5 * x]
            uv += [x, y]
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            idx += [a, a + 1, a + n + 1, a, a + n + 1, a + n]
    blobs = [packed(pos, 'f'), packed(nrm, 'f'), packed(tan, 'f'), packed(joints, 'H'), packed(weights, 'f'),
             packed(dpos, 'f'), packed(dnrm, 'f'), packed(dtan, 'f'), packed(idx, 'H'), packed(uv, 'f')]
    views, accessors, offset = [], [], 0
    kinds = [('VEC3', 5126), ('VEC3', 5126), ('VEC4', 5126), ('VEC4', 5123), ('VEC4', 5126),
             ('VEC3', 5126), ('VEC3', 5126), ('VEC3', 5126), ('SCALAR', 5123), ('VEC2', 5126)]
    for b, (blob, (kind, component)) in enumerate(zip(blobs, kinds)):
        views.append({'buffer': 0, 'byteOffset': offset, 'byteLength': len(blob)})
        count = len(blob) // ({'VEC2': 8, 'VEC3': 12, 'VEC4': 16 if component == 5126 else 8, 'SCALAR': 2}[kind])
        accessor = {'bufferView': len(views) - 1, 'componentType': component, 'count': count, 'type': kind}
        if len(accessors) == 0:
            accessor['min'], accessor['max'] = [0, 0, 0], [1, 1, 0]
        accessors.append(accessor)
        offset += (len(blob) + 3) // 4 * 4
        blobs[b] = blob + b'\0' * ((4 - len(blob) % 4) % 4)
    scale = [-1.0, 1.0, 1.0] if mirror else [1.0, 1.0, 1.0]
    doc = {
        'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': [0, 1]}],
        'nodes': [{'mesh': 0, 'skin': 0}, {'children': [2]},
                  {'translation': [1.0, 0.0, 0.0], 'rotation': [0.0, 0.2588190, 0.0, 0.9659258], 'scale': scale}],
        'skins': [{'joints': [1, 2]}],
        'meshes': [{'weights': [0.7], 'primitives': [{
            'attributes': {'POSITION': 0, 'NORMAL': 1, 'TANGENT': 2, 'JOINTS_0': 3, 'WEIGHTS_0': 4},
            'targets': [{'POSITION': 5, 'NORMAL': 6, 'TANGENT': 7}], 'indices': 8}]}],
        'bufferViews': views, 'accessors': accessors,
    }
    # identity inverse binds: joint 2's rest transform is then part of the pose
    write_gltf(path, doc, blobs)
    return doc


def baked_frames(path):
    scene = ref.Scene(path)
    prim = scene.doc['meshes'][0]['primitives'][0]['attributes']
    return scene.acc(prim['NORMAL']), scene.acc(prim['TANGENT']), scene.acc(prim['POSITION'])


def check_frames(label, normals, tangents):
    worst_unit, worst_dot = 0.0, 0.0
    for nv, tv in zip(normals, tangents):
        worst_unit = max(worst_unit, abs(math.sqrt(sum(x * x for x in tv[:3])) - 1.0),
                         abs(math.sqrt(sum(x * x for x in nv)) - 1.0))
        worst_dot = max(worst_dot, abs(sum(nv[i] * tv[i] for i in range(3))))
        if tv[3] not in (1.0, -1.0):
            fail('%s: tangent w %r is not exactly +1 or -1' % (label, tv[3]))
    if worst_unit > 1e-4 or worst_dot > 1e-4:
        fail('%s: frames not orthonormal: |length - 1| %.3g, |n.t| %.3g' % (label, worst_unit, worst_dot))
    return worst_unit, worst_dot


def check_baked_frames(label, path):
    """Every baked primitive with TANGENT: unit, orthogonal to its normal, w exactly +1 or -1."""
    baked = ref.Scene(path)
    for mesh in baked.doc['meshes']:
        for primitive in mesh['primitives']:
            attributes = primitive['attributes']
            if 'TANGENT' in attributes:
                check_frames(label, baked.acc(attributes['NORMAL']), baked.acc(attributes['TANGENT']))


def case_frames(bumpview, assets, work):
    results = {}
    for mirror in (False, True):
        path = os.path.join(work, 'frame_%s.gltf' % ('mirrored' if mirror else 'plain'))
        doc = frame_asset(path, mirror)
        out = path + '.baked.glb'
        run([bumpview, 'export', path, '-o', out])
        normals, tangents, positions = baked_frames(out)
        results[mirror] = check_frames(path, normals, tangents)
        rest_w = [1.0 if i % 2 else -1.0 for j in range(6) for i in range(6)]
        weights = [i / 5 for j in range(6) for i in range(6)]  # on the mirrored joint
        for v, tv in enumerate(tangents):
            # the blended matrix mirrors where (1 - x) * I + x * (mirrored) has a negative determinant
            blended_mirrors = mirror and weights[v] > 0.5
            want = -rest_w[v] if blended_mirrors else rest_w[v]
            if tv[3] != want:
                fail('%s: vertex %d (weight %.1f on the %s joint) has w %r, not %r' %
                     (path, v, weights[v], 'mirrored' if mirror else 'plain', tv[3], want))
        expected = ref.Scene(path).draws(None)
        compare(os.path.basename(path), None, ref.Scene(out).draws(), expected)
    print('frames: unit within %.2g, orthogonal within %.2g; w flips where the blended joint mirrors'
          % (max(results[True][0], results[False][0]), max(results[True][1], results[False][1])))


def case_defaults(bumpview, assets, work):
    """The scene as authored: MorphPrimitivesTest with its mesh.weights, skins at their static
    joints; a shot of every animated asset shows geometry."""
    for name, rel in sorted(ANIMATED.items()):
        path = os.path.join(assets, rel)
        if not os.path.exists(path):
            sys.exit(77)
        compare(name + ' (as authored)', None, export(bumpview, path, os.path.join(work, name + '.default.glb')),
                ref.Scene(path).draws(None))
    # MorphPrimitivesTest's weight 0.5 moves it: its default shape is not its base mesh
    morph = ref.Scene(os.path.join(assets, ANIMATED['MorphPrimitivesTest']))
    base = morph.draws(None)
    for m in morph.doc['meshes']:
        m['weights'] = [0.0 for _ in m.get('weights', [])]
    if max_diff(base[0][3], morph.draws(None)[0][3]) < 1e-3:
        fail('MorphPrimitivesTest: its default weights do not move it, the check proves nothing')
    print('defaults: %d assets as authored match' % len(ANIMATED))


def case_shots(bumpview, assets, work):
    for name, rel in sorted(ANIMATED.items()):
        png = os.path.join(work, name + '.ppm')
        done = subprocess.run([bumpview, 'shot', os.path.join(assets, rel), '-o', png, '--size', '96x72'],
                              capture_output=True, text=True)
        if done.returncode == 5 or 'EGL' in done.stderr and done.returncode != 0:
            print('SKIP: no headless OpenGL: ' + done.stderr.strip())
            sys.exit(77)
        if done.returncode != 0:
            fail('shot of %s: %s' % (name, done.stderr.strip()))
        data = open(png, 'rb').read()
        parts = data.split(b'\n', 3)
        pixels = parts[3]
        background = pixels[:3]
        covered = sum(1 for i in range(0, len(pixels), 3) if abs(pixels[i] - background[0]) +
                      abs(pixels[i + 1] - background[1]) + abs(pixels[i + 2] - background[2]) > 24)
        share = covered / (len(pixels) / 3)
        if share < 0.01:
            fail('shot of %s shows no geometry (%.2f%% of pixels differ from the corner)' % (name, 100 * share))
        print('%s: %.0f%% of the shot covered' % (name, 100 * share))


def case_sequence(bumpview, assets, work):
    """--frames writes each frame as the one shot at that time would (the same camera given)."""
    path = os.path.join(assets, ANIMATED['BoxAnimated'])
    pattern = os.path.join(work, 'seq_%03d.ppm')
    camera = ['--size', '64x48', '--distance', '6', '--target', '0,0,0']
    done = subprocess.run([bumpview, 'shot', path, '-o', pattern, '--frames', '0:2:0.5'] + camera,
                          capture_output=True, text=True)
    if done.returncode != 0:
        if 'EGL' in done.stderr:
            sys.exit(77)
        fail('--frames: ' + done.stderr.strip())
    files = [pattern % i for i in range(5)]
    if not all(os.path.exists(f) for f in files) or os.path.exists(pattern % 5):
        fail('--frames 0:2:0.5 must write exactly frames 0..4 of %s' % pattern)
    images = [open(f, 'rb').read() for f in files]
    if len(set(images)) < 3:
        fail('--frames: BoxAnimated does not move over 2 s')
    for i, t in enumerate([0, 0.5, 1.0, 1.5, 2.0]):
        single = os.path.join(work, 'single.ppm')
        run([bumpview, 'shot', path, '-o', single, '--time', str(t)] + camera)
        if open(single, 'rb').read() != images[i]:
            fail('--frames: frame %d differs from the shot at --time %s' % (i, t))
    base = os.path.join(work, 'numbered.ppm')
    run([bumpview, 'shot', path, '-o', base, '--frames', '0:0.1:0.1'] + camera)
    if not os.path.exists(os.path.join(work, 'numbered_0000.ppm')) or not os.path.exists(
            os.path.join(work, 'numbered_0001.ppm')):
        fail('--frames without a %d pattern must write NAME_0000.ext, NAME_0001.ext')
    run([bumpview, 'shot', path, '-o', os.path.join(work, 'x.png'), '--frames', '1:0:1'], expect=2)
    run([bumpview, 'shot', path, '-o', os.path.join(work, 'x_%s.png'), '--frames', '0:1:1'], expect=2)
    print('--frames: 5 frames equal to the 5 single shots')


def case_bad_input(bumpview, assets, work):
    src = os.path.join(work, 'frame_bad.gltf')
    doc = frame_asset(src, False)
    blobs = open(src + '.bin', 'rb').read()

    def variant(label, change, expect_text):
        d = json.loads(json.dumps(doc))
        change(d)
        path = os.path.join(work, 'bad_%s.gltf' % label)
        open(path + '.bin', 'wb').write(blobs)
        d['buffers'][0]['uri'] = os.path.basename(path) + '.bin'
        open(path, 'w').write(json.dumps(d))
        done = run([bumpview, 'export', path, '-o', path + '.glb'], expect=3)
        if path not in done.stderr or expect_text not in done.stderr:
            fail('%s: the message must name the file and say "%s": %s' % (label, expect_text, done.stderr.strip()))

    variant('joint_range', lambda d: d['skins'][0].update(joints=[1]), 'has 1 joints')
    variant('joint_node', lambda d: d['skins'][0].update(joints=[1, 9]), 'node 9 does not exist')
    variant('node_weights', lambda d: d['nodes'][0].update(weights=[1, 2]), '2 weights for the 1 morph targets')

    def animation(d, times, values):
        n = len(d['accessors'])
        d['accessors'] += [{'bufferView': 0, 'componentType': 5126, 'count': times, 'type': 'SCALAR'},
                           {'bufferView': 0, 'componentType': 5126, 'count': values, 'type': 'VEC3'}]
        d['animations'] = [{'channels': [{'sampler': 0, 'target': {'node': 2, 'path': 'translation'}}],
                            'samplers': [{'input': n, 'output': n + 1}]}]
    variant('not_increasing', lambda d: animation(d, 4, 4), 'times must increase')  # positions: 0,0,0,0.2 ...
    variant('output_count', lambda d: (animation(d, 2, 3), d['accessors'][-2].update(bufferView=0)), 'output')
    run([bumpview, 'export', src, '-o', src + '.glb', '--time', '1'], expect=2)  # --time needs --bake-pose
    done = run([bumpview, 'export', src, '-o', src + '.glb', '--bake-pose', '--animation', 'nope'], expect=2)
    if 'no animation is named "nope"' not in done.stderr:
        fail('an unknown animation name: ' + done.stderr.strip())
    print('bad input: each refused with the file named')


def case_inspect(bumpview, assets, work):
    """inspect lists animations (interpolations, duration), skins and morph targets, and finds
    weights that do not sum to one, joints that move nothing, and NORMAL deltas without TANGENT."""
    report = json.loads(run([bumpview, 'inspect', os.path.join(assets, ANIMATED['InterpolationTest']),
                             '--json']).stdout)
    by_kind = {k: sum(a[k] for a in report['animations']) for k in ('linear', 'step', 'cubic_spline')}
    if len(report['animations']) != 9 or by_kind != {'linear': 3, 'step': 3, 'cubic_spline': 3}:
        fail('InterpolationTest: animations %s' % report['animations'])
    if abs(report['animations'][0]['end'] - 1.6666666) > 1e-4:
        fail('InterpolationTest: animation 0 ends at %s' % report['animations'][0]['end'])
    cesium = json.loads(run([bumpview, 'inspect', os.path.join(assets, ANIMATED['CesiumMan']), '--json']).stdout)
    if cesium['skins'] != [{'joints': 19, 'skinned_primitives': 1, 'unused_joints': 0, 'max_influences': 4}]:
        fail('CesiumMan: skins %s' % cesium['skins'])
    morph = json.loads(run([bumpview, 'inspect', os.path.join(assets, ANIMATED['MorphPrimitivesTest']),
                            '--json']).stdout)
    if [p['default_weights'] for p in morph['primitives']] != [[0.5], [0.5]]:
        fail('MorphPrimitivesTest: default weights %s' % [p['default_weights'] for p in morph['primitives']])

    path = os.path.join(work, 'inspected.gltf')
    doc = frame_asset(path, False)
    data = bytearray(open(path + '.bin', 'rb').read())
    weights_at = doc['bufferViews'][4]['byteOffset']
    struct.pack_into('<4f', data, weights_at, 0.5, 0.2, 0.0, 0.0)  # vertex 0 sums to 0.7
    open(path + '.bin', 'wb').write(bytes(data))
    del doc['meshes'][0]['primitives'][0]['targets'][0]['TANGENT']
    doc['skins'][0]['joints'] = [1, 2, 0]  # joint 2 weighs nothing
    doc['materials'] = [{'normalTexture': {'index': 0}}]
    doc['textures'] = [{'source': 0}]
    png = os.path.join(work, 'flat.png')
    open(png, 'wb').write(flat_png())
    doc['images'] = [{'uri': 'flat.png'}]
    doc['meshes'][0]['primitives'][0]['material'] = 0
    doc['meshes'][0]['primitives'][0]['attributes']['TEXCOORD_0'] = 9
    doc['buffers'][0]['uri'] = os.path.basename(path) + '.bin'
    open(path, 'w').write(json.dumps(doc))
    done = run([bumpview, 'inspect', path, '--json'], expect=None)
    report = json.loads(done.stdout)
    found = {f['code']: f for f in report['findings']}
    for code, severity in (('skin-weights', 'warning'), ('unused-joints', 'note'), ('morph-without-tangents', 'warning')):
        if code not in found or found[code]['severity'] != severity:
            fail('inspect of %s: no %s %s among %s' % (path, severity, code, sorted(found)))
    if report['skins'][0]['unused_joints'] != 1 or report['primitives'][0]['weights_normalized'] != 1:
        fail('inspect of %s: skins %s, primitive %s' % (path, report['skins'], report['primitives'][0]))
    print('inspect: animations, skins, morph targets and their findings')


def flat_png():
    import zlib
    raw = b''.join(b'\0' + b'\x80\x80\xff' * 4 for _ in range(4))
    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 4, 4, 8, 2, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))


def case_batch(bumpview, assets, work):
    """Batch "time" (a list) and "animation": each job the image of shot --time with the same
    camera; a job without them is the scene as authored again."""
    box = os.path.abspath(os.path.join(assets, ANIMATED['BoxAnimated']))  # the jobs file is elsewhere
    jobs = os.path.join(work, 'jobs.json')
    camera = {'size': '64x48', 'distance': 6, 'target': [0, 0, 0]}
    entries = [dict(asset=box, time=[0.5, 1.5], **camera), dict(asset=box, name='rest', **camera),
               dict(asset=box, name='named', time=1.0, animation='0', output='named-{time}.ppm', **camera)]
    open(jobs, 'w').write(json.dumps({'output_dir': 'out', 'jobs': entries}))
    run([bumpview, 'batch', jobs])
    out = os.path.join(work, 'out')
    checks = [('BoxAnimated-pbr-rgb8-lit-64x48-t0.5.png', ['--time', '0.5']),
              ('BoxAnimated-pbr-rgb8-lit-64x48-t1.5.png', ['--time', '1.5']),
              ('rest-pbr-rgb8-lit-64x48.png', []), ('named-1.ppm', ['--time', '1', '--animation', '0'])]
    for name, args in checks:
        single = os.path.join(work, 'single' + os.path.splitext(name)[1])
        run([bumpview, 'shot', box, '-o', single, '--size', '64x48', '--distance', '6', '--target', '0,0,0'] + args)
        if not os.path.exists(os.path.join(out, name)) or ref_pixels(os.path.join(out, name)) != ref_pixels(single):
            fail('batch job %s is not the shot %s' % (name, ' '.join(args)))
    print('batch: time lists and animation match the shots')


def ref_pixels(path):
    return open(path, 'rb').read()


def main():
    case, bumpview, assets, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    cases = {
        'skins': lambda: case_reference(bumpview, assets, work, ['CesiumMan', 'SimpleSkin', 'RiggedSimple']),
        'nodes': lambda: case_reference(bumpview, assets, work, ['BoxAnimated', 'AnimatedTriangle']),
        'morphs': lambda: case_reference(bumpview, assets, work, ['AnimatedMorphCube', 'SimpleMorph',
                                                                  'MorphPrimitivesTest']),
        'interpolation': lambda: case_interpolation(bumpview, assets, work),
        'frames': lambda: case_frames(bumpview, assets, work),
        'defaults': lambda: case_defaults(bumpview, assets, work),
        'shots': lambda: case_shots(bumpview, assets, work),
        'sequence': lambda: case_sequence(bumpview, assets, work),
        'bad_input': lambda: case_bad_input(bumpview, assets, work),
        'inspect': lambda: case_inspect(bumpview, assets, work),
        'batch': lambda: case_batch(bumpview, assets, work),
    }
    cases[case]()


if __name__ == '__main__':
    main()
