#!/usr/bin/env python3
"""walk-legs.py: the legs of a walk, walkstart and walkend for a figure of the
biped class, solved by inverse kinematics.

    tools/walk-legs.py [--figure FIGURE.yaml] [--action walk|walkstart|walkend]

Without --action it prints the leg entries of all three actions as YAML, to
paste into an action file (the library's are bobby's, the default figure);
with --action it prints one whole action file (action, class, reference and
the pelvis and leg bones) that choreo loads as it is. Run from anywhere;
needs PyYAML (Debian: python3-yaml).

The legs are read from the figure: the lengths of the bones playing l_thigh
and l_calf (hanging straight down at rest, as the biped's do), the ankle's
height above the sole and where the heel and toe contacts are (the ends of
l_heel and l_toe, relative to the ankle, both on the sole). For bobby (the
walks' reference size) that is thigh 0.44, calf 0.42, the ankle 0.075 above
the sole, the heel contact 0.03 behind the ankle and the toe contact 0.13
ahead of it. The walk's distances (the step, the pelvis bob, the swinging
foot's lift) scale with the legs (thigh + calf) against bobby's 0.86, its
angles (the foot at heel strike and at toe-off) and timing stay, and the
action's `reference` is the figure's pelvis length, so that its pelvis
translations play unscaled on that figure.

Time t is the action's frame.
The body travels g(t) over the ground; a foot on the ground keeps one point
(heel, whole sole, or toe) fixed on it, so in the character frame that point
moves back by g(t): a path that follows the heels and toes then carries the
figure by exactly g. In the walk g = v t (a steady speed), with double
support: the leading heel strikes (frame 0, 12) two frames before the
trailing toe leaves (frame 14, 2), so a foot is on the ground at every frame.
walkstart speeds up from standing (g = v t^2 / 24), walkend slows down to it
(g = v t - v t^2 / 24).
"""
import argparse
import sys

import yaml

from math import acos, atan2, cos, pi, sin, sqrt, radians, degrees

BOBBY_LEGS = 0.44 + 0.42  # the legs the walk's distances were made for
B0, BOFF = -14.0, 36.0   # foot angle at heel strike (toe up) and toe-off
ROLES = ("pelvis", "l_thigh", "l_calf", "l_foot", "l_heel", "l_toe")


def configure(thigh, calf, ankle, heel, toe):
    """Set the legs: thigh and calf lengths, the ankle's height above the
    sole, the heel contact `heel` behind the ankle and the toe contact `toe`
    ahead of it; the walk's distances scale by K."""
    global L1, L2, R, HB, TF, K, HIP, S, V, ZS, STRIKE, TOE_OFF
    L1, L2, R, HB, TF = thigh, calf, ankle, heel, toe
    K = round((L1 + L2) / BOBBY_LEGS, 12)
    HIP = round(L1 + L2 + R, 12)   # hip height standing
    S = 0.62 * K         # one step; a cycle (two steps) is 2 S
    V = S / 12           # per frame
    ZS = 6 * V - HB      # heel strike: the stance ankle passes under the hip at t = 6
    STRIKE = stance(0, ZS)   # ankle and angle at heel strike
    TOE_OFF = stance(14, ZS)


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
    foot that stays (choreo(5) "A path" steps from f to f + 1 with the contact planted
    at f)."""
    return 0.002 * K * max(0.0, t - (off - 2))


def ease(s):
    return (1 - cos(pi * s)) / 2


EARLY = 0.02  # frames


def heel_off(t, start, frames):
    """A flat foot rolling onto its toe from frame `start` to start +
    frames. The roll begins EARLY before `start`, so that at `start` the
    heel is already off the floor (by about 6 microns, past the 1e-6 tie
    of choreo(5) "A path"): a path that follows contacts then has the toe planted alone
    when the foot turns about it (choreo(5) "A path" keeps the contact planted the
    frame before when heel and toe tie)."""
    return BOFF * ease((t - start + EARLY) / (frames + EARLY))


def stance(t, heel_z0):
    """The walk's stance foot from heel strike at t = 0 (heel at heel_z0)
    to toe-off at t = 14, the ground moving back by V t."""
    g = V * t
    if t <= 2:
        b = B0 * (1 - ease(t / 2))
        return ankle_on(-HB, b, heel_z0 - g), b
    if t < 8:
        return ankle_on(-HB, 0, heel_z0 - g), 0.0
    b = heel_off(t, 8, 6)
    return ankle_on(TF, b, heel_z0 + HB + TF - g, leaving(t, 14)), b


def swing(s, a0, b0, a1, b1, lift):
    """From ankle a0 at foot angle b0 to a1 at b1, s in [0, 1]."""
    e = ease(s)
    y = a0[0] + (a1[0] - a0[0]) * e + lift * sin(pi * s)
    z = a0[1] + (a1[1] - a0[1]) * e
    return (y, z), b0 + (b1 - b0) * e


def walk_foot(t):
    t %= 24
    if t <= 14:
        return stance(t, ZS)
    return swing((t - 14) / 10, TOE_OFF[0], TOE_OFF[1], STRIKE[0], STRIKE[1], 0.07 * K)


def bob(t):
    """The walk's hip height: lowest at heel strike (t = 0, 12)."""
    return round(HIP - 0.027 * K, 12) - K * 0.021 * cos(2 * pi * t / 12)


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


def emit(name, frames, hip, feet_at, header="", hip_back=None):
    rows = {"pelvis": [], "l_thigh": [], "l_calf": [], "l_foot": [],
            "r_thigh": [], "r_calf": [], "r_foot": []}
    for t in range(frames + 1):
        feet = feet_at(t)
        check_floor(name, t, hip(t), feet)
        back = hip_back(t) if hip_back else 0.0
        rows["pelvis"].append({"translate": "[0, %.5f, %s]" % (hip(t) - HIP, ("%.5f" % -back) if hip_back else "0")})
        for side in ("l", "r"):
            th, kn, fo = leg(hip(t), *feet[side])
            rows[side + "_thigh"].append({"tilt": "%.6f" % th})
            rows[side + "_calf"].append({"tilt": "%.6f" % kn})
            rows[side + "_foot"].append({"tilt": "%.6f" % fo})
    print(header or "# %s" % name)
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
    if t < 8:
        right = (ankle_on(-HB, 0, -HB - g), 0.0)
    else:
        b = heel_off(t, 8, 6)
        right = (ankle_on(TF, b, TF - g), b)
    # left: rolls onto its toe (its heel already a few microns up at frame 0, so
    # that the path's first planted contact is a toe: see heel_off), then
    # swings to strike with its heel: at frame 12 it is still 0.01 mm above
    # the floor, so that played backwards the left foot leaves from the
    # right toe's support (the heel, tied with that toe, would be kept)
    if t <= 3:
        b = 20 * ease((t + EARLY) / (3 + EARLY))
        left = (ankle_on(TF, b, TF - g, leaving(t, 3)), b)
    else:
        a0 = ankle_on(TF, 20, TF - V * 9 / 24, leaving(3, 3))
        left = swing((t - 3) / 9, a0, 20, STRIKE[0], STRIKE[1], 0.06 * K)
        if t == 12:
            left = ((left[0][0] + 1e-5 * K, left[0][1]), left[1])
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
        right = swing((t - 2) / 7, a0, BOFF, land, 0.0, 0.05 * K)
    else:
        right = (ankle_on(-HB, 0, -HB + 6 * V - g), 0.0)
    return {"l": left, "r": right}


def end_hip(t):
    return bob(0) + (HIP - bob(0)) * ease(t / 12)


SIT_FRAMES = 18


def sit_u(t):
    return ease(t / SIT_FRAMES)


def sit_hip(t):
    """Sitting down on a seat 0.45 high at the reference size: the hip
    joints come to rest a thigh's radius (0.075) above it, 0.525, going
    back and down along a straight line, eased, the legs bending to it."""
    return HIP + (0.525 * K - HIP) * sit_u(t)


def sit_back(t):
    """How far back the hips go: seated, the thigh (from the hip to a knee
    straight above the ankle, 0.03 higher) lies almost level."""
    knee_y = L2 + R
    return sqrt(L1 * L1 - (0.525 * K - knee_y) ** 2) * sit_u(t)


def sit_feet(t):
    """Both feet stay flat where they stand, under the knees at the end."""
    ankle = (R, sit_back(t))
    return {"l": (ankle, 0.0), "r": (ankle, 0.0)}


ACTIONS = {  # name: frames, hip, feet, cyclic, advance (steps), hips back
    "walk": (24, bob, walk_feet, True, 2, None),
    "walkstart": (12, start_hip, start_feet, False, 0.5, None),
    "walkend": (12, end_hip, end_feet, False, 0.5, None),
    "sit": (SIT_FRAMES, sit_hip, sit_feet, False, 0, sit_back),
}


def fail(message):
    sys.exit("walk-legs.py: " + message)


def bones_by_role(figure):
    """The figure's bones by the role each plays (`as`, or its name)."""
    found = {}
    stack = [figure.get("patriarch") or fail("the figure has no patriarch")]
    while stack:
        bone = stack.pop()
        found[bone.get("as", bone.get("name"))] = bone
        stack.extend(bone.get("children") or [])
    return found


def vector(bone, key, default):
    value = bone.get(key, default)
    if not (isinstance(value, list) and len(value) == 3):
        fail("bone '%s': %s is not [x, y, z]" % (bone.get("name"), key))
    return [float(v) for v in value]


def read_legs(path):
    """thigh, calf, ankle height, heel, toe and the pelvis length of the
    figure in `path`, from its bones of the biped roles."""
    with open(path) as f:
        figure = yaml.safe_load(f)
    if not isinstance(figure, dict) or "figure" not in figure:
        fail("%s: not a figure file" % path)
    bones = bones_by_role(figure)
    for role in ROLES:
        if role not in bones:
            fail("%s: no bone plays the role '%s'" % (path, role))
        if bones[role].get("rotate"):
            fail("%s: bone '%s' has a rest rotation" % (path, bones[role]["name"]))
    lengths = []
    for role in ("l_thigh", "l_calf"):
        x, y, z = vector(bones[role], "extent", None)
        if x != 0 or z != 0 or y >= 0:
            fail("%s: bone '%s' does not hang straight down" % (path, bones[role]["name"]))
        lengths.append(-y)
    contact = {}
    for role in ("l_heel", "l_toe"):
        bone = bones[role]
        position = vector(bone, "position", [0, 0, 0])
        extent = vector(bone, "extent", None)
        contact[role] = [p + e for p, e in zip(position, extent)]
    (_, hy, hz), (_, ty, tz) = contact["l_heel"], contact["l_toe"]
    if abs(hy - ty) > 1e-9 or hy >= 0 or hz >= 0 or tz <= 0:
        fail("%s: the heel and toe contacts are not on one sole below the ankle, "
             "the heel behind and the toe ahead" % path)
    px, py, pz = vector(bones["pelvis"], "extent", None)
    return lengths[0], lengths[1], -hy, -hz, tz, (px * px + py * py + pz * pz) ** 0.5


def main():
    parser = argparse.ArgumentParser(
        description="The legs of a walk, walkstart and walkend for a figure of the biped "
        "class, solved by inverse kinematics from the figure's own leg lengths.")
    parser.add_argument("--figure", default=None,
                        help="the figure file (default: the library's bobby)")
    parser.add_argument("--action", choices=sorted(ACTIONS),
                        help="print this action as a whole action file; without it, "
                        "the leg entries of the three walks (sit: sitting down on a "
                        "seat 0.45 high at the reference size, the feet flat where "
                        "they stand)")
    parser.add_argument("--name", help="the action's name (default: the --action)")
    args = parser.parse_args()
    figure = args.figure or __file__.rsplit("/", 2)[0] + "/choreos/library/figures/bobby.yaml"
    thigh, calf, ankle, heel, toe, pelvis = read_legs(figure)
    configure(thigh, calf, ankle, heel, toe)
    if not args.action:
        for name in ("walk", "walkstart", "walkend"):
            frames, hip, feet = ACTIONS[name][:3]
            emit(name, frames, hip, feet)
        return
    frames, hip, feet, cyclic, steps, back = ACTIONS[args.action]
    header = ("# The legs of %s, solved by tools/walk-legs.py for %s.\n"
              "action: %s\nclass: biped\nreference: %.6g\n%s"
              "advance: [0, 0, %.6g]\nbones:"
              % (args.action, figure.rsplit("/", 1)[-1], args.name or args.action, pelvis,
                 "cyclic: true\n" if cyclic else "", S * steps))
    emit(args.action, frames, hip, feet, header, back)


main()
