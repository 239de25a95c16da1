"""Latency of the cager viewer's server: GET /api/meta and /api/phi one connection each, then
the same with 31 stalled connections open (a body that never arrives), then a 10^12-byte body.

python3 crates/cager-view/bench/latency.py target/release/cager demo.cager
"""
import socket, subprocess, sys, time, statistics
cager, fit = sys.argv[1], sys.argv[2]
p = subprocess.Popen([cager, "view", fit, "--no-open", "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
url = p.stdout.readline().split()[-1]
port = int(url.rstrip("/").rsplit(":", 1)[1])
def get(path="/api/meta"):
    s = socket.create_connection(("127.0.0.1", port))
    s.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
    n = 0
    while True:
        b = s.recv(1 << 16)
        if not b: break
        n += len(b)
    s.close()
    return n
def bench(k, path="/api/meta"):
    t = []
    for _ in range(k):
        t0 = time.perf_counter(); get(path); t.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(t), max(t)
print("idle /api/meta ms (median, max):", bench(200))
print("idle /api/phi ms (median, max):", bench(20, "/api/phi"))
stalled = []
for _ in range(31):
    s = socket.create_connection(("127.0.0.1", port))
    s.sendall(f"POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Length: 1000\r\n\r\n".encode())
    stalled.append(s)
time.sleep(0.3)
print("31 stalled, /api/meta ms (median, max):", bench(200))
s = socket.create_connection(("127.0.0.1", port))
s.sendall(f"POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Length: 1000000000000\r\n\r\n".encode())
print("huge body answer:", s.recv(100).split(b"\r\n")[0])
print("alive after:", bench(10))
p.kill()
