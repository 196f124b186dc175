"""Distributed directional occlusion: ms/frame, memory and exchange per rank.

Renders a scene of ParaViewPlugin/Testing/TestDirectionalOcclusionDistributed.py
in pvbatch on 1 rank and under mpirun on 2 and 4 ranks (each rank drawing its
own piece, the occlusion shared; and, for comparison, every piece gathered
onto rank 0), for the CT head (.vti) and a synthetic N^3 volume (ParaView's
Wavelet, generated piece by piece). From the ranks' logs (-v INFO) it takes
each rank's uploaded texture bytes and, per shared frame, the exchange's
bytes, messages and time, and prints one CSV row per run:

  volume,ranks,mode,ms_frame_median,largest_rank_texture_MiB,
  sent_KiB_per_rank,received_KiB_per_rank,messages_per_rank,
  exchange_ms,in_collectives_ms,own_lines_ms,exchange_share

exchange_ms: readback, all-gathers and the product of the factors, median
over frames of the rank with the least waiting (its in-collectives time is
the closest to the transfer itself); own_lines_ms: the extra occlusion pass
that computes a piece's own line states; exchange_share: exchange_ms over
ms/frame. Then a model of the exchange at 64 and 256 ranks
(docs/distributed.md): bytes sent per rank scale with a piece's screen
footprint (about P^(-2/3) of the whole for a block split), received bytes
with P times that (an all-gather), messages as 3 (P - 1); the fit to the
measured 2- and 4-rank bytes is printed next to the model.

Usage: python3 dovr-distributed-bench.py --plugin SO --data cranium_ct.vti
       [--synthetic 512] [--frames 5] [--ranks 1 2 4] [--size 256]
"""
import argparse
import math
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "ParaViewPlugin", "Testing",
                     "TestDirectionalOcclusionDistributed.py")
PVBATCH = os.environ.get("DOVR_PVBATCH", "pvbatch")
MPIEXEC = os.environ.get("DOVR_MPIEXEC", "mpirun")


def run(ranks, options, timeout):
    command = [PVBATCH]
    if ranks > 1:
        command = [MPIEXEC, "--oversubscribe", "-np", str(ranks)]
        if os.geteuid() == 0:
            command.insert(1, "--allow-run-as-root")
        command += [PVBATCH, "--mpi"]
    command += ["--force-offscreen-rendering", "-v", "1", SCENE] + options
    env = dict(os.environ, OMPI_MCA_btl_vader_single_copy_mechanism="none")
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env,
                            timeout=timeout, check=False)
    text = result.stdout.decode("utf-8", "replace")
    if result.returncode != 0:
        sys.stderr.write(text[-3000:])
        raise SystemExit("%s failed (%d)" % (" ".join(command), result.returncode))
    return text


def per_rank(text, pattern):
    """{rank: [match, ...]} for log lines of pvbatch.N (pvbatch: rank 0) matching pattern."""
    found = {}
    for line in text.splitlines():
        match = re.search(r"\[pvbatch\.?(\d*)\s*\].*" + pattern, line)
        if match:
            found.setdefault(int(match.group(1) or 0), []).append(match)
    return found


def measure(label, ranks, mode, options, frames, timeout):
    output = options[options.index("--output") + 1]
    if os.path.exists(output + ".timing"):
        os.remove(output + ".timing")
    text = run(ranks, options + (["--gather"] if mode == "gathered" else []) +
               ["--frames", str(frames)], timeout)
    with open(output + ".timing") as written:
        timing = re.search(r"ms/frame median=([0-9.]+)", written.read())
    uploads = per_rank(text, r"uploaded (\d+) bytes of volume texture")
    largest = max((int(m[0].group(2)) for m in uploads.values()), default=0)
    frames_log = per_rank(
        text, r"shared frame of \d+ processes: \d+ pieces in front, sent (\d+) bytes, received "
        r"(\d+) bytes, (\d+) messages, exchange ([0-9.]+) ms \(in collectives ([0-9.]+) ms\), "
        r"own lines ([0-9.]+) ms, frame ([0-9.]+) ms")
    row = {"volume": label, "ranks": ranks, "mode": mode,
           "ms": float(timing.group(1)) if timing else float("nan"),
           "texture_mib": largest / 2.0 ** 20}
    if frames_log:
        # The last `frames` frames of every rank (the first ones upload).
        stats = {}
        for rank, matches in frames_log.items():
            tail = matches[-frames:]
            stats[rank] = [statistics.median(float(m.group(i)) for m in tail) for i in range(2, 9)]
        calm = min(stats, key=lambda r: stats[r][4])  # the rank that waited least
        row.update(sent=statistics.median(s[0] for s in stats.values()) / 1024.0,
                   received=statistics.median(s[1] for s in stats.values()) / 1024.0,
                   messages=statistics.median(s[2] for s in stats.values()),
                   exchange=stats[calm][3], collectives=stats[calm][4],
                   own=statistics.median(s[5] for s in stats.values()))
        row["share"] = row["exchange"] / row["ms"] if row["ms"] > 0 else float("nan")
    return row


def print_row(row):
    fields = [row["volume"], str(row["ranks"]), row["mode"], "%.1f" % row["ms"],
              "%.1f" % row["texture_mib"]]
    if "sent" in row:
        fields += ["%.1f" % row["sent"], "%.1f" % row["received"], "%d" % row["messages"],
                   "%.2f" % row["exchange"], "%.2f" % row["collectives"], "%.1f" % row["own"],
                   "%.3f" % row["share"]]
    else:
        fields += [""] * 7
    print(",".join(fields))
    sys.stdout.flush()


def model(rows):
    """Bytes and messages per rank at 64 and 256 ranks, fitted to the measured ones."""
    print("\n# exchange model per rank and frame (all-gather of every piece's states)")
    print("volume,ranks,sent_KiB,received_KiB,messages,"
          "t_all_gather_ms(10GB/s,2us),t_direct_send_ms(10GB/s,2us)")
    for volume in sorted({r["volume"] for r in rows}):
        shared = [r for r in rows if r["volume"] == volume and "sent" in r and r["ranks"] > 1]
        if not shared:
            continue
        # sent(P) = s1 * P^(-2/3): one factor fitted over the measured ranks.
        s1 = statistics.mean(r["sent"] * r["ranks"] ** (2.0 / 3.0) for r in shared)
        for r in shared:
            print("%s,%d (measured),%.1f,%.1f,%d,," % (volume, r["ranks"], r["sent"],
                                                       r["received"], r["messages"]))
        for p in (64, 256):
            sent = s1 * p ** (-2.0 / 3.0)
            received = sent * (p - 1)
            messages = 3 * (p - 1)
            bandwidth = 10e9 / 1e3  # bytes per ms
            latency = 2e-3  # ms per message
            all_gather = messages * latency + 1024.0 * (sent + received) / bandwidth
            # Direct send to the pieces behind only: about P^(1/3) of them
            # (a column of a block split), so received ~ sent * P^(1/3).
            behind = p ** (1.0 / 3.0)
            direct = 2 * behind * latency + 1024.0 * sent * (1 + behind) / bandwidth
            print("%s,%d (model),%.1f,%.1f,%d,%.2f,%.2f"
                  % (volume, p, sent, received, messages, all_gather, direct))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True, help="the CT head as .vti")
    parser.add_argument("--synthetic", type=int, default=512, help="N of the N^3 volume (0: none)")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--timeout", type=int, default=1800)
    parser.add_argument("--outdir", default="/tmp", help="where the last images go")
    args = parser.parse_args()
    volumes = [("ct-head", ["--data", args.data])]
    if args.synthetic:
        volumes.append(("synthetic-%d" % args.synthetic, ["--wavelet", str(args.synthetic)]))
    print("volume,ranks,mode,ms_frame_median,largest_rank_texture_MiB,sent_KiB_per_rank,"
          "received_KiB_per_rank,messages_per_rank,exchange_ms,in_collectives_ms,own_lines_ms,"
          "exchange_share")
    rows = []
    for label, source in volumes:
        output = os.path.join(args.outdir, "distributed-bench-%s.png" % label)
        options = ["--plugin", args.plugin, "--output", output, "--size", str(args.size)] + source
        for ranks in args.ranks:
            for mode in (["pieces", "gathered"] if ranks > 1 else ["one"]):
                row = measure(label, ranks, mode, options, args.frames, args.timeout)
                rows.append(row)
                print_row(row)
    model(rows)


main()
