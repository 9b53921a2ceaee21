"""Many clients at once against radreg-web, on loopback: N requests in parallel (each on its own
connection), and more live streams than web.max_streams. Meanwhile /api/overview must keep
answering and its version (every sample the DDS side takes) keep advancing: a crowd of HTTP
clients never stalls the DDS side. Usage: flood.py HOST PORT CONNECTIONS STREAMS"""
import http.client
import json
import sys
import threading
import time

host, port, connections, streams = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
codes, lock = {}, threading.Lock()


def count(code):
    with lock:
        codes[code] = codes.get(code, 0) + 1


def request(path):
    try:
        c = http.client.HTTPConnection(host, port, timeout=20)
        c.request("GET", path)
        r = c.getresponse()
        r.read()
        count(r.status)
        c.close()
    except OSError as e:
        count(type(e).__name__)


def stream(opened):
    try:
        c = http.client.HTTPConnection(host, port, timeout=20)
        c.request("GET", "/api/events")
        r = c.getresponse()
        count(f"stream {r.status}")
        opened.append(c)  # held open until the end
        if r.status != 200:
            r.read()
    except OSError as e:
        count(type(e).__name__)


def overview():
    c = http.client.HTTPConnection(host, port, timeout=5)
    t = time.monotonic()
    c.request("GET", "/api/overview")
    body = json.loads(c.getresponse().read())
    return body["version"], time.monotonic() - t


v0, _ = overview()
opened = []
threads = [threading.Thread(target=stream, args=(opened,)) for _ in range(streams)]
threads += [threading.Thread(target=request, args=(p,)) for p in
            ["/api/bias", "/metrics", "/api/history", "/nope"] * (connections // 4)]
for t in threads:
    t.start()
slowest = 0.0
versions = [v0]
for _ in range(6):
    time.sleep(0.5)
    v, took = overview()
    versions.append(v)
    slowest = max(slowest, took)
for t in threads:
    t.join()
for c in opened:
    c.close()
print(json.dumps({"codes": codes, "overview_versions": versions, "slowest_overview_s": round(slowest, 3)}))
assert versions[-1] > versions[0], f"the DDS side took nothing during the flood: {versions}"
assert slowest < 2.0, f"/api/overview took {slowest} s during the flood"
assert codes.get("stream 503", 0) >= 1, f"no stream was refused beyond max_streams: {codes}"
assert set(k for k in codes if not str(k).startswith("stream")) <= {200, 404}, f"codes: {codes}"
