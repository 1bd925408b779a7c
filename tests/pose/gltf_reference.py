"""An independent evaluation of glTF 2.0 poses, written from the spec (sections 3.5, 3.6, 3.7.2.2,
3.7.3.3, 3.11 and Appendix C) for the tests: it reads a .gltf/.glb with json and struct and
computes each drawn primitive's world-space triangles at a time. It shares no code with bumpview
and is formulated differently on purpose: skinned positions as sum(w * world(joint) * IBM) * p,
with the mesh node's transform left out, as the spec says, rather than through the mesh node."""
import json
import math
import os
import struct

COMPONENT = {5120: ('b', 1), 5121: ('B', 1), 5122: ('h', 2), 5123: ('H', 2), 5125: ('I', 4), 5126: ('f', 4)}
NORMALIZE = {5120: lambda v: max(v / 127.0, -1.0), 5121: lambda v: v / 255.0,
             5122: lambda v: max(v / 32767.0, -1.0), 5123: lambda v: v / 65535.0}
WIDTH = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3, 'VEC4': 4, 'MAT4': 16}


def load(path):
    data = open(path, 'rb').read()
    buffers = []
    if data[:4] == b'glTF':
        length = struct.unpack_from('<I', data, 12)[0]
        doc = json.loads(data[20:20 + length])
        at = 20 + length
        bin_chunk = data[at + 8:at + 8 + struct.unpack_from('<I', data, at)[0]] if at < len(data) else b''
    else:
        doc = json.loads(data)
        bin_chunk = b''
    for buffer in doc.get('buffers', []):
        uri = buffer.get('uri')
        if uri is None:
            buffers.append(bin_chunk)
        elif uri.startswith('data:'):
            import base64
            buffers.append(base64.b64decode(uri.split(',', 1)[1]))
        else:
            from urllib.parse import unquote
            buffers.append(open(os.path.join(os.path.dirname(path), unquote(uri)), 'rb').read())
    return doc, buffers


def read_elements(doc, buffers, view_index, offset, count, component, width, normalized):
    fmt, size = COMPONENT[component]
    view = doc['bufferViews'][view_index]
    base = view.get('byteOffset', 0) + offset
    stride = view.get('byteStride', 0) or size * width
    raw = buffers[view['buffer']]
    out = []
    for i in range(count):
        values = list(struct.unpack_from('<%d%s' % (width, fmt), raw, base + i * stride))
        if normalized and component in NORMALIZE:
            values = [NORMALIZE[component](v) for v in values]
        out.append([float(v) for v in values])
    return out


def accessor(doc, buffers, index):
    a = doc['accessors'][index]
    width = WIDTH[a['type']]
    if 'bufferView' in a:
        values = read_elements(doc, buffers, a['bufferView'], a.get('byteOffset', 0), a['count'],
                               a['componentType'], width, a.get('normalized', False))
    else:
        values = [[0.0] * width for _ in range(a['count'])]
    sparse = a.get('sparse')
    if sparse:
        ind = sparse['indices']
        indices = read_elements(doc, buffers, ind['bufferView'], ind.get('byteOffset', 0), sparse['count'],
                                ind['componentType'], 1, False)
        val = sparse['values']
        replaced = read_elements(doc, buffers, val['bufferView'], val.get('byteOffset', 0), sparse['count'],
                                 a['componentType'], width, a.get('normalized', False))
        for i, v in zip(indices, replaced):
            values[int(i[0])] = v
    return values


# ---- column-major 4x4 matrices as lists of 16 -------------------------------------------------

def mat_mul(a, b):
    return [sum(a[k * 4 + r] * b[c * 4 + k] for k in range(4)) for c in range(4) for r in range(4)]


def mat_from_trs(t, q, s):
    x, y, z, w = q
    r = [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
         2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
         2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)]
    m = [0.0] * 16
    for c in range(3):
        for row in range(3):
            m[c * 4 + row] = r[c * 3 + row] * s[c]
        m[12 + c] = t[c]
    m[15] = 1.0
    return m


def transform_point(m, p):
    return [m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] for r in range(3)]


def inverse_transpose3(m):
    a = [[m[c * 4 + r] for c in range(3)] for r in range(3)]  # a[row][col]
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    cof = [[(a[(r + 1) % 3][(c + 1) % 3] * a[(r + 2) % 3][(c + 2) % 3] -
             a[(r + 1) % 3][(c + 2) % 3] * a[(r + 2) % 3][(c + 1) % 3]) for c in range(3)] for r in range(3)]
    return [[cof[r][c] / det for c in range(3)] for r in range(3)]  # (A^-1)^T = cof / det


def normalize(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v] if n > 0 else v


# ---- Appendix C: interpolation ------------------------------------------------------------------

def sample(times, values, interpolation, t, width, is_rotation):
    """values: list of floats, width per element."""
    def element(i):
        return values[i * width:(i + 1) * width]
    cubic = interpolation == 'CUBICSPLINE'
    def value(k):
        return element(3 * k + 1) if cubic else element(k)
    n = len(times)
    if t <= times[0]:
        return value(0)
    if t >= times[-1]:
        return value(n - 1)
    k = max(i for i in range(n - 1) if times[i] <= t)
    td = times[k + 1] - times[k]
    u = (t - times[k]) / td
    if interpolation == 'STEP':
        return value(k)
    if cubic:
        p0, m0 = element(3 * k + 1), [td * x for x in element(3 * k + 2)]
        p1, m1 = element(3 * (k + 1) + 1), [td * x for x in element(3 * (k + 1))]
        u2, u3 = u * u, u * u * u
        out = [(2 * u3 - 3 * u2 + 1) * p0[i] + (u3 - 2 * u2 + u) * m0[i] + (-2 * u3 + 3 * u2) * p1[i] +
               (u3 - u2) * m1[i] for i in range(width)]
        return normalize(out) if is_rotation else out
    a, b = value(k), value(k + 1)
    if not is_rotation:
        return [a[i] + u * (b[i] - a[i]) for i in range(width)]
    dot = sum(a[i] * b[i] for i in range(4))
    if dot < 0:
        b, dot = [-x for x in b], -dot
    if dot > 0.9999999:
        return normalize([a[i] + u * (b[i] - a[i]) for i in range(4)])
    theta = math.acos(min(1.0, dot))
    sa, sb = math.sin((1 - u) * theta) / math.sin(theta), math.sin(u * theta) / math.sin(theta)
    return normalize([sa * a[i] + sb * b[i] for i in range(4)])


class Scene:
    def __init__(self, path):
        self.doc, self.buffers = load(path)

    def acc(self, i):
        return accessor(self.doc, self.buffers, i)

    def target_count(self, mesh):
        return len(self.doc['meshes'][mesh]['primitives'][0].get('targets', []))

    def pose_nodes(self, time, animations):
        """Local TRS (or matrix) and morph weights per node, with the animations at `time`."""
        doc = self.doc
        state = []
        for node in doc.get('nodes', []):
            weights = node.get('weights')
            if weights is None and 'mesh' in node:
                weights = doc['meshes'][node['mesh']].get('weights')
            if weights is None and 'mesh' in node:
                weights = [0.0] * self.target_count(node['mesh'])
            state.append({'t': list(node.get('translation', [0, 0, 0])), 'r': list(node.get('rotation', [0, 0, 0, 1])),
                          's': list(node.get('scale', [1, 1, 1])), 'matrix': node.get('matrix'),
                          'weights': list(weights or [])})
        for a in animations:
            animation = doc['animations'][a]
            for channel in animation['channels']:
                target = channel['target']
                if 'node' not in target:
                    continue
                sampler = animation['samplers'][channel['sampler']]
                times = [v[0] for v in self.acc(sampler['input'])]
                values = [x for v in self.acc(sampler['output']) for x in v]
                path = target['path']
                node = state[target['node']]
                width = {'translation': 3, 'rotation': 4, 'scale': 3}.get(path, len(node['weights']))
                v = sample(times, values, sampler.get('interpolation', 'LINEAR'), time, width, path == 'rotation')
                key = {'translation': 't', 'rotation': 'r', 'scale': 's', 'weights': 'weights'}[path]
                node[key] = v
                if path != 'weights':
                    node['matrix'] = None
        return state

    def world_matrices(self, state):
        doc = self.doc
        world = [None] * len(state)
        def visit(n, parent):
            s = state[n]
            local = list(s['matrix']) if s['matrix'] else mat_from_trs(s['t'], s['r'], s['s'])
            world[n] = mat_mul(parent, local)
            for c in doc['nodes'][n].get('children', []):
                visit(c, world[n])
        identity = [1.0 if i % 5 == 0 else 0.0 for i in range(16)]
        scene = doc['scenes'][doc.get('scene', 0)]
        for root in scene['nodes']:
            visit(root, identity)
        return world

    def draws(self, time=None, animations=None):
        """[(mesh index, primitive index, node, triangles of world positions, of world normals)]."""
        doc = self.doc
        if animations is None:
            animations = range(len(doc.get('animations', []))) if time is not None else []
        state = self.pose_nodes(time or 0.0, animations)
        world = self.world_matrices(state)
        out = []
        for n, node in enumerate(doc['nodes']):
            if 'mesh' not in node or world[n] is None:
                continue
            skin = doc['skins'][node['skin']] if 'skin' in node else None
            joint_matrices = None
            if skin:
                ibm = self.acc(skin['inverseBindMatrices']) if 'inverseBindMatrices' in skin else None
                joint_matrices = [mat_mul(world[j], ibm[i] if ibm else [1.0 if k % 5 == 0 else 0.0 for k in range(16)])
                                  for i, j in enumerate(skin['joints'])]
            for p, primitive in enumerate(doc['meshes'][node['mesh']]['primitives']):
                if primitive.get('mode', 4) != 4:
                    continue
                out.append((node['mesh'], p, n) + self.posed_primitive(primitive, state[n]['weights'], world[n],
                                                                       joint_matrices))
        return out

    def posed_primitive(self, primitive, weights, node_world, joint_matrices):
        attributes = primitive['attributes']
        positions = self.acc(attributes['POSITION'])
        normals = self.acc(attributes['NORMAL']) if 'NORMAL' in attributes else None
        for t, target in enumerate(primitive.get('targets', [])):
            w = weights[t] if t < len(weights) else 0.0
            if w == 0.0:
                continue
            for key, array in (('POSITION', positions), ('NORMAL', normals)):
                if key in target and array is not None:
                    for v, d in enumerate(self.acc(target[key])):
                        array[v] = [array[v][i] + w * d[i] for i in range(3)]
        sets = []
        k = 0
        while joint_matrices and 'JOINTS_%d' % k in attributes:
            sets.append((self.acc(attributes['JOINTS_%d' % k]), self.acc(attributes['WEIGHTS_%d' % k])))
            k += 1
        world_positions, world_normals = [], []
        for v in range(len(positions)):
            if sets:
                m = [0.0] * 16
                total = sum(w for _, ws in sets for w in ws[v])
                for js, ws in sets:
                    for j, w in zip(js[v], ws[v]):
                        if w:
                            m = [m[i] + (w / total) * joint_matrices[int(j)][i] for i in range(16)]
            else:
                m = node_world
            world_positions.append(transform_point(m, positions[v]))
            if normals is not None:
                it = inverse_transpose3(m)
                nv = normals[v]
                world_normals.append(normalize([sum(it[r][c] * nv[c] for c in range(3)) for r in range(3)]))
        indices = [i[0] for i in self.acc(primitive['indices'])] if 'indices' in primitive else list(range(len(positions)))
        tri_positions = [world_positions[int(i)] for i in indices]
        tri_normals = [world_normals[int(i)] for i in indices] if normals is not None else None
        return tri_positions, tri_normals
