#!/usr/bin/env python3
"""Writes the two Blender-shaped BVH fixtures from a Y-up BVH, independently of slopewalk's C
code (plain Python, no third-party module):

  positions.bvh  Blender's default export shape: every joint with 6 channels, Xposition
                 Yposition Zposition Xrotation Yrotation Zrotation, the position channels
                 holding the joint's translation (its OFFSET, as Blender writes it for bones
                 that do not move), angles re-expressed in the XYZ order, values "%.6f";
  zup.bvh        the same as Blender's world holds it: Z up, the source's up axis +Y mapped
                 to +Z and its +Z to -Y (Blender's BVH import and export axes: x, y, z ->
                 x, -z, y), every OFFSET, root position and local rotation turned with it
                 (R' = A R A^T).

The fixtures in tests/data/blender/ were made from `slopewalk gen -o DIR --people 1 --slopes 0
--duration 3.5 --fps 30` (DIR/p1_0.bvh, the generator's person 0 at level), which the tests
regenerate with sw_gen_walk to compare against:
  make_fixtures.py DIR/p1_0.bvh tests/data/blender
"""
import math
import sys

AXES = {"X": 0, "Y": 1, "Z": 2}


def rot(axis, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    i, j = (axis + 1) % 3, (axis + 2) % 3
    m[i][i], m[i][j], m[j][i], m[j][j] = c, -s, s, c
    return m


def mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def transpose(a):
    return [[a[c][r] for c in range(3)] for r in range(3)]


def apply(a, v):
    return [sum(a[r][k] * v[k] for k in range(3)) for r in range(3)]


def euler_xyz(m, near):
    """Angles (x, y, z) in degrees with m = Rx(x) Ry(y) Rz(z), the set nearest `near`."""
    b = math.degrees(math.asin(max(-1.0, min(1.0, m[0][2]))))
    a = math.degrees(math.atan2(-m[1][2], m[2][2]))
    c = math.degrees(math.atan2(-m[0][1], m[0][0]))
    candidates = [(a, b, c), (a + 180.0, 180.0 - b, c + 180.0)]
    best = None
    for cand in candidates:
        shifted = [v + 360.0 * round((n - v) / 360.0) for v, n in zip(cand, near)]
        dist = sum((v - n) ** 2 for v, n in zip(shifted, near))
        if best is None or dist < best[0]:
            best = (dist, shifted)
    return best[1]


def read_bvh(path):
    tokens = open(path).read().split()
    joints, stack, i = [], [], 0
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1, "end": None})
            i += 2
        elif t == "End":
            joints[stack[-1]]["end"] = [float(x) for x in tokens[i + 4:i + 7]]
            i += 8  # End Site { OFFSET x y z }
        elif t == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            joints[-1]["offset"] = [float(x) for x in tokens[i + 1:i + 4]]
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            joints[-1]["channels"] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            i += 1
    frames = int(tokens[i + 2])
    frame_time = tokens[i + 5]
    values = [float(x) for x in tokens[i + 6:]]
    width = sum(len(j["channels"]) for j in joints)
    rows = [values[f * width:(f + 1) * width] for f in range(frames)]
    return joints, frame_time, rows


def local(joint, row, first):
    """The joint's translation (OFFSET with position channels replacing their components) and
    rotation matrix (its rotation channels composed in listed order)."""
    t = list(joint["offset"])
    m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for k, name in enumerate(joint["channels"]):
        v = row[first + k]
        if name.endswith("position"):
            t[AXES[name[0]]] = v
        else:
            m = mul(m, rot(AXES[name[0]], v))
    return t, m


def write(path, joints, frame_time, rows, turn):
    out = ["HIERARCHY"]
    children = {i: [k for k, j in enumerate(joints) if j["parent"] == i] for i in range(len(joints))}

    def node(i, depth):
        ind = "\t" * depth
        j = joints[i]
        o = apply(turn, j["offset"])
        out.append("%s%s %s" % (ind, "JOINT" if depth else "ROOT", j["name"]))
        out.append("%s{" % ind)
        out.append("%s\tOFFSET %.6f %.6f %.6f" % (ind, o[0], o[1], o[2]))
        out.append("%s\tCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation" % ind)
        for k in children[i]:
            node(k, depth + 1)
        if j["end"] is not None:
            e = apply(turn, j["end"])
            out.extend(["%s\tEnd Site" % ind, "%s\t{" % ind,
                        "%s\t\tOFFSET %.6f %.6f %.6f" % (ind, e[0], e[1], e[2]), "%s\t}" % ind])
        out.append("%s}" % ind)

    node(0, 0)
    out += ["MOTION", "Frames: %d" % len(rows), "Frame Time: %.6f" % float(frame_time)]
    firsts, n = [], 0
    for j in joints:
        firsts.append(n)
        n += len(j["channels"])
    near = [[0.0, 0.0, 0.0] for _ in joints]
    for row in rows:
        line = []
        for i, j in enumerate(joints):
            t, m = local(j, row, firsts[i])
            t = apply(turn, t)
            near[i] = euler_xyz(mul(mul(turn, m), transpose(turn)), near[i])
            line += ["%.6f" % v for v in t + near[i]]
        out.append(" ".join(line))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(out) + "\n")


def main():
    joints, frame_time, rows = read_bvh(sys.argv[1])
    identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    y_to_z = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]  # (x, y, z) -> (x, -z, y)
    write(sys.argv[2] + "/positions.bvh", joints, frame_time, rows, identity)
    write(sys.argv[2] + "/zup.bvh", joints, frame_time, rows, y_to_z)


main()
