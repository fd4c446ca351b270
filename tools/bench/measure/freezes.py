import sys, statistics
# usage: freezes.py LOG...  For each key frame: the longest present interval within 0.3 s of it
# (intervals ending at frames presented from the key's frame to 300 ms later), the new state's
# steady frame (median present interval from 0.35 s after the key to the next key), freeze =
# worst > 33 ms and > 2 x steady.
for path in sys.argv[1:]:
    rows=[l.rstrip('\n').split('\t') for l in open(path)][1:]
    fr=[(int(r[0]), float(r[1]), float(r[2]), r[3] if len(r)>3 else '') for r in rows]
    keys=[i for i,(n,p,f,inp) in enumerate(fr) if inp and i>0 and p > fr[0][1]+500]
    freezes=0; out=[]
    quiet=[]
    for j,i in enumerate(keys):
        t=fr[i][1]
        nxt = fr[keys[j+1]][1] if j+1 < len(keys) else fr[-1][1]
        ints=[fr[k][1]-fr[k-1][1] for k in range(i, len(fr)) if fr[k][1] <= t+300]
        worst=max(ints)
        steadyints=[fr[k][1]-fr[k-1][1] for k in range(i+1,len(fr)) if t+350 <= fr[k][1] < nxt]
        steadyms=[fr[k][2] for k in range(i+1,len(fr)) if t+350 <= fr[k][1] < nxt]
        st=statistics.median(steadyms) if steadyms else 0
        fz = worst>33 and worst>2*st
        freezes+=fz
        out.append("%s %.0f%s" % (fr[i][3], worst, '*' if fz else ''))
    # worst interval away from keys (no key within 0.5 s)
    kt=[fr[i][1] for i in keys]
    for k in range(1,len(fr)):
        if fr[k][1] < fr[0][1]+500: continue
        if all(abs(fr[k][1]-x) > 500 and abs(fr[k-1][1]-x)>500 for x in kt): quiet.append(fr[k][1]-fr[k-1][1])
    print("%s: %d of %d keys freeze; quiet worst %.1f ms; first frame at %.0f ms" % (path, freezes, len(keys), max(quiet) if quiet else 0, fr[0][1]))
    print("   " + "  ".join(out))
