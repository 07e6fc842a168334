#!/usr/bin/env python3
"""Replace the particle data of a DynamO config (made by dynamod) with riser's initial state.

riser's `random_beds` (sim/particles/initial_particles.cpp): random sequential addition of
disks, each centre uniform in [r, L - r]^2, rejected while it overlaps an earlier disk (minimum
image), velocity components uniform in [-a, a] with a = 1 (no momentum zeroing).
In DynamO's reduced units sigma = 1, m = 1, velocity unit 1 m/s/(1 m/s); the box is centred on
the origin, so positions are shifted by -L/2.  z = 0 and v_z = 0 for every disk.

usage: riser_init.py IN.xml OUT.xml SEED
"""
import math
import random
import sys
import xml.etree.ElementTree as ET


def main():
    src, dst, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
    tree = ET.parse(src)
    root = tree.getroot()
    size = root.find("Simulation/SimulationSize")
    lx, ly = float(size.get("x")), float(size.get("y"))
    assert abs(lx - ly) < 1e-9, "expected a square box"
    pts = root.findall("ParticleData/Pt")
    n = len(pts)
    rng = random.Random(seed)
    sigma, r = 1.0, 0.5
    # cell grid of side >= sigma for the overlap test
    nc = max(1, int(lx // sigma))
    cw = lx / nc
    grid = {}
    pos = []

    def free(x, y):
        cx, cy = int(x // cw) % nc, int(y // cw) % nc
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in grid.get(((cx + dx) % nc, (cy + dy) % nc), ()):
                    ex = pos[j][0] - x
                    ey = pos[j][1] - y
                    ex -= lx * round(ex / lx)
                    ey -= ly * round(ey / ly)
                    if ex * ex + ey * ey < sigma * sigma:
                        return False
        return True

    vel = []
    for k in range(n):
        for attempt in range(100000):
            x = rng.uniform(r, lx - r)
            y = rng.uniform(r, ly - r)
            if free(x, y):
                break
        else:
            sys.exit("no free place for particle %d" % k)
        grid.setdefault((int(x // cw) % nc, int(y // cw) % nc), []).append(len(pos))
        pos.append((x, y))
        vel.append((rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)))

    for pt, (x, y), (vx, vy) in zip(pts, pos, vel):
        p, v = pt.find("P"), pt.find("V")
        p.set("x", repr(x - 0.5 * lx)); p.set("y", repr(y - 0.5 * ly)); p.set("z", "0")
        v.set("x", repr(vx)); v.set("y", repr(vy)); v.set("z", "0")
    tree.write(dst, xml_declaration=True, encoding="utf-8")
    m2 = sum(vx * vx + vy * vy for vx, vy in vel) / (2 * n)
    px = sum(v[0] for v in vel); py = sum(v[1] for v in vel)
    print("riser_init: N=%d L=%.6f <v_i^2>=%.5f P=(%.3f, %.3f)" % (n, lx, m2, px, py))


if __name__ == "__main__":
    main()
