#!/usr/bin/env python3
"""The legs of the library's walk, walkstart and walkend, solved by inverse
kinematics (run from the repository root; prints the leg entries of each
action as YAML, to paste into choreos/library/actions/).

The legs are bobby's (the walks' reference size): thigh 0.44, calf 0.42, the
ankle 0.075 above the sole, the heel contact 0.03 behind the ankle and the
toe contact 0.13 ahead of it, both on the sole. Time t is the action's frame.
The body travels g(t) over the ground; a foot on the ground keeps one point
(heel, whole sole, or toe) fixed on it, so in the character frame that point
moves back by g(t): a path that follows the heels and toes then carries the
figure by exactly g. In the walk g = v t (a steady speed), with double
support: the leading heel strikes (frame 0, 12) two frames before the
trailing toe leaves (frame 14, 2), so a foot is on the ground at every frame.
walkstart speeds up from standing (g = v t^2 / 24), walkend slows down to it
(g = v t - v t^2 / 24).
"""
import sys
from math import acos, atan2, cos, pi, sin, sqrt, radians, degrees

L1, L2, R, HB, TF = 0.44, 0.42, 0.075, 0.03, 0.13
HIP = 0.935              # hip height standing
S = 0.62                 # one step; a cycle (two steps) is 2 S
V = S / 12               # per frame
B0, BOFF = -14.0, 36.0   # foot angle at heel strike (toe up) and toe-off
ZS = 6 * V - HB          # heel strike: the stance ankle passes under the hip at t = 6


def rot(b, y, z):
    b = radians(b)
    return (y * cos(b) - z * sin(b), y * sin(b) + z * cos(b))


def ankle_on(point, b, ground_z, up=0.0):
    """Ankle (y, z) with the foot at angle b and its point (heel or toe) on
    the ground at ground_z (or `up` above it)."""
    py, pz = rot(b, -R, point)
    return (up - py, ground_z - pz)


def leaving(t, off):
    """A toe that leaves the floor at frame `off` rises 2 mm a frame over
    the two frames before, its place on the floor kept, so that the other
    foot (down from frame off - 2) is the lower one well before it goes,
    whatever the figure's proportions and timing: the path then follows the
    foot that stays (SPEC 8.1 steps from f to f + 1 with the contact planted
    at f)."""
    return 0.002 * max(0.0, t - (off - 2))


def ease(s):
    return (1 - cos(pi * s)) / 2


def stance(t, heel_z0):
    """The walk's stance foot from heel strike at t = 0 (heel at heel_z0)
    to toe-off at t = 14, the ground moving back by V t."""
    g = V * t
    if t <= 2:
        b = B0 * (1 - ease(t / 2))
        return ankle_on(-HB, b, heel_z0 - g), b
    if t <= 8:
        return ankle_on(-HB, 0, heel_z0 - g), 0.0
    b = BOFF * ease((t - 8) / 6)
    return ankle_on(TF, b, heel_z0 + HB + TF - g, leaving(t, 14)), b


def swing(s, a0, b0, a1, b1, lift):
    """From ankle a0 at foot angle b0 to a1 at b1, s in [0, 1]."""
    e = ease(s)
    y = a0[0] + (a1[0] - a0[0]) * e + lift * sin(pi * s)
    z = a0[1] + (a1[1] - a0[1]) * e
    return (y, z), b0 + (b1 - b0) * e


STRIKE = stance(0, ZS)   # ankle and angle at heel strike
TOE_OFF = stance(14, ZS)


def walk_foot(t):
    t %= 24
    if t <= 14:
        return stance(t, ZS)
    return swing((t - 14) / 10, TOE_OFF[0], TOE_OFF[1], STRIKE[0], STRIKE[1], 0.07)


def bob(t):
    """The walk's hip height: lowest at heel strike (t = 0, 12)."""
    return 0.908 - 0.021 * cos(2 * pi * t / 12)


def leg(hip_y, ankle, b):
    dy, dz = ankle[0] - hip_y, ankle[1]
    d = sqrt(dy * dy + dz * dz)
    if d > L1 + L2 + 1e-9:
        raise SystemExit("the leg cannot reach: %g" % d)
    k = acos(min(1.0, (d * d - L1 * L1 - L2 * L2) / (2 * L1 * L2)))
    phi = atan2(-dz, -dy)
    t1 = phi - atan2(L2 * sin(k), L1 + L2 * cos(k))
    t2 = t1 + k
    return degrees(t1), degrees(k), b - degrees(t2)


def check_floor(name, t, hip_y, feet):
    """No contact below the floor."""
    for side, (a, b) in feet.items():
        for p in (-HB, TF):
            py, _ = rot(b, -R, p)
            if a[0] + py < -1e-6:
                raise SystemExit("%s t=%g %s below the floor: %g" % (name, t, side, a[0] + py))


def emit(name, frames, hip, feet_at):
    rows = {"pelvis": [], "l_thigh": [], "l_calf": [], "l_foot": [],
            "r_thigh": [], "r_calf": [], "r_foot": []}
    for t in range(frames + 1):
        feet = feet_at(t)
        check_floor(name, t, hip(t), feet)
        rows["pelvis"].append({"translate": "[0, %.5f, 0]" % (hip(t) - HIP)})
        for side in ("l", "r"):
            th, kn, fo = leg(hip(t), *feet[side])
            rows[side + "_thigh"].append({"tilt": "%.6f" % th})
            rows[side + "_calf"].append({"tilt": "%.6f" % kn})
            rows[side + "_foot"].append({"tilt": "%.6f" % fo})
    print("# %s" % name)
    for bone, entries in rows.items():
        print("  %s:" % bone)
        for t, e in enumerate(entries):
            fields = ", ".join("%s: %s" % kv for kv in e.items())
            fields = fields.replace("-0.000000", "0").replace("-0.00000", "0")
            print("    - {%s%s}" % (fields, ", frames: 1" if t else ""))


def walk_feet(t):
    return {"l": walk_foot(t), "r": walk_foot(t + 12)}


def start_feet(t):
    g = V * t * t / 24
    # right: stands flat, rolls onto its toe as in the walk's own frame 12
    if t <= 8:
        right = (ankle_on(-HB, 0, -HB - g), 0.0)
    else:
        b = BOFF * ease((t - 8) / 6)
        right = (ankle_on(TF, b, TF - g), b)
    # left: rolls onto its toe, then swings to strike with its heel
    if t <= 3:
        b = 20 * ease(t / 3)
        left = (ankle_on(TF, b, TF - g, leaving(t, 3)), b)
    else:
        a0 = ankle_on(TF, 20, TF - V * 9 / 24, leaving(3, 3))
        left = swing((t - 3) / 9, a0, 20, STRIKE[0], STRIKE[1], 0.06)
    return {"l": left, "r": right}


def start_hip(t):
    return HIP + (bob(0) - HIP) * ease(t / 12)


def end_feet(t):
    g = V * t - V * t * t / 24
    # left: strikes with its heel and stays
    if t <= 2:
        b = B0 * (1 - ease(t / 2))
        left = (ankle_on(-HB, b, ZS - g), b)
    else:
        left = (ankle_on(-HB, 0, ZS - g), 0.0)
    # right: leaves on its toe at t = 2, lands flat beside the left at 9
    toe_z = TF - 6 * V   # its toe's ground point in the walk's frame 0
    if t <= 2:
        b = BOFF * ease((t + 4) / 6)
        right = (ankle_on(TF, b, toe_z - g, leaving(t, 2)), b)
    elif t < 9:
        a0 = ankle_on(TF, BOFF, toe_z - (V * 2 - V * 4 / 24), leaving(2, 2))
        land = ankle_on(-HB, 0, -HB + 6 * V - (V * 9 - V * 81 / 24))
        right = swing((t - 2) / 7, a0, BOFF, land, 0.0, 0.05)
    else:
        right = (ankle_on(-HB, 0, -HB + 6 * V - g), 0.0)
    return {"l": left, "r": right}


def end_hip(t):
    return bob(0) + (HIP - bob(0)) * ease(t / 12)


USAGE = """usage: tools/walk-legs.py
  Prints the leg entries of the library's walk, walkstart and walkend actions,
  solved by inverse kinematics, as YAML (about 400 lines) to paste into
  choreos/library/actions/. Takes no options; run from the repository root.
  -h, --help   this text
"""


def main(argv):
    if argv:
        wanted = argv in (["-h"], ["--help"])
        (sys.stdout if wanted else sys.stderr).write(USAGE)
        return 0 if wanted else 2
    emit("walk", 24, bob, walk_feet)
    emit("walkstart", 12, start_hip, start_feet)
    emit("walkend", 12, end_hip, end_feet)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
