import sys
# usage: jit_frames.py FRAMELOG JITLOG: LLVM modules created inside a presented frame (between its
# drawing start, present_ms - frame_ms, and its present), after the first frame; and outside
# any frame (start-up, idle-time first draws).
rows=[l.rstrip('\n').split('\t') for l in open(sys.argv[1])][1:]
fr=[(int(r[0]), float(r[1]), float(r[2]), r[3] if len(r)>3 else '') for r in rows]
jit=[(float(a), b) for a,b in (l.rstrip('\n').split('\t') for l in open(sys.argv[2]))]
inside={}; idle=0; before=0
for t,name in jit:
    if t < fr[0][1]-fr[0][2]: before+=1; continue
    hit=[f for f in fr if f[1]-f[2] <= t <= f[1]]
    if hit: inside.setdefault(hit[0][0], []).append(name)
    else: idle+=1
print("%s: %d modules before the first frame, %d between frames (idle-time first draws), %d inside %d frames" % (sys.argv[1], before, idle, sum(len(v) for v in inside.values()), len(inside)))
for n,v in sorted(inside.items()):
    f=fr[n-1]
    # the last key applied at or before this frame
    last=[g for g in fr[:n] if g[3]]
    print("   frame %d (%.1f ms, last input '%s' at frame %d): %s" % (n, f[2], last[-1][3] if last else '', last[-1][0] if last else 0, ' '.join(v)))
