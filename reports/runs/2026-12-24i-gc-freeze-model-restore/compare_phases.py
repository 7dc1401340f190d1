import re, sys, collections
def groups(path):
    lines=open(path).read().splitlines()
    prev=None; g=collections.defaultdict(float); marks={}
    for l in lines:
        m=re.match(r'\s*([\d.]+) (.*)',l)
        if not m: continue
        t=float(m.group(1)); msg=m.group(2)
        if 'done' in msg or 'ready' in msg: marks[msg]=t
        if prev:
            phase='exp' if 'status done' in marks and prev[0]>=marks['status done'] else ('forced' if 'repro done' in marks and prev[0]>=marks['repro done'] else 'repro')
            name=prev[1].replace("Running stage '","").rstrip("':")
            kind='eval' if name.startswith('evaluate') else ('collect/expert' if name.split('@')[0] in ('collect','expert') else 'other')
            g[(phase,kind)]+=t-prev[0]
        prev=(t,msg)
    return g
a=groups(sys.argv[1]); b=groups(sys.argv[2])
for k in sorted(set(a)|set(b)): print(f"{k[0]:7s} {k[1]:15s} {a.get(k,0):7.1f} {b.get(k,0):7.1f}")
