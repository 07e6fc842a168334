#!/usr/bin/python3
"""The latency of steering a running riser (docs/api.md, "Steering a run").

Starts riserd (one worker, one thread) on a free loopback port with a fresh data directory,
submits the reference riser for 10 s of simulated time, and once it has made 200 steps sends
COUNT merge patches of the inlet's velocity (6.5 and 6.6 m/s in turn) PAUSE seconds apart.
Each PATCH is answered once the run has taken the change at a step boundary, so the time from
sending it to its answer is the latency from a PATCH to the step that applies it. Prints the
median, worst and best, the medians of the first and the last 20 (whether the latency grows with
the changes already made), and the run's speed. Usage:

    bench/steering_latency.py [RISERD] [COUNT] [PAUSE_S]

RISERD defaults to build/release/server/riserd; COUNT to 200; PAUSE_S to 0.02.
"""
import json
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    riserd = sys.argv[1] if len(sys.argv) > 1 else "build/release/server/riserd"
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    pause_s = float(sys.argv[3]) if len(sys.argv) > 3 else 0.02
    port = free_port()
    base = f"http://127.0.0.1:{port}/api/v1"

    def call(method, path, body=None, content_type="application/json"):
        request = urllib.request.Request(
            base + path, method=method,
            data=None if body is None else json.dumps(body).encode(),
            headers={"Content-Type": content_type})
        with urllib.request.urlopen(request, timeout=60) as answer:
            return json.loads(answer.read() or b"null")

    with tempfile.TemporaryDirectory() as data:
        daemon = subprocess.Popen([riserd, "--listen", f"127.0.0.1:{port}", "--data", data,
                                   "--workers", "1", "--threads-per-run", "1"],
                                  stderr=subprocess.DEVNULL)
        try:
            for _ in range(200):
                try:
                    call("GET", "/runs")
                    break
                except OSError:
                    time.sleep(0.05)
            run = call("POST", "/runs", {"preset": "inelastic",
                                         "overrides": {"time": {"end_s": 10.0}}})["id"]
            while call("GET", f"/runs/{run}")["progress"]["steps"] < 200:
                time.sleep(0.05)
            latencies_ms = []
            for k in range(count):
                patch = {"boundaries": {"bottom": {"inflow_velocity_m_s": 6.5 + 0.1 * (k % 2)}}}
                start = time.perf_counter()
                call("PATCH", f"/runs/{run}", patch, "application/merge-patch+json")
                latencies_ms.append((time.perf_counter() - start) * 1e3)
                time.sleep(pause_s)
            steps_per_s = call("GET", f"/runs/{run}")["progress"]["steps_per_s"]
            call("POST", f"/runs/{run}/cancel")
        finally:
            daemon.terminate()
            daemon.wait()
    head, tail = latencies_ms[:20], latencies_ms[-20:]
    print(f"{count} PATCHes of a running riser, from sending to the answer naming the step:")
    print(f"  median {statistics.median(latencies_ms):.2f} ms, worst {max(latencies_ms):.2f} ms, "
          f"best {min(latencies_ms):.2f} ms")
    print(f"  first 20: median {statistics.median(head):.2f} ms; "
          f"last 20: median {statistics.median(tail):.2f} ms")
    print(f"  the run at {steps_per_s:.0f} steps/s ({1e3 / steps_per_s:.2f} ms a step)")


if __name__ == "__main__":
    main()
