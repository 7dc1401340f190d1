import collections, sys
path=sys.argv[1]; rate=float(sys.argv[2]); depth_filter=sys.argv[3:] 
tot=0; fn=collections.Counter(); own=collections.Counter()
for line in open(path):
    stack,_,n=line.rstrip().rpartition(' '); n=int(n)
    frames=stack.split(';')
    if 'select (selectors' in stack or 'accept' in stack: continue
    tot+=n
    seen=set()
    for f in frames:
        key=f.split(' (')[0]+' '+(f.split('(')[1].split(':')[0].split('/')[-2:] and '/'.join(f.split('(')[1].split(':')[0].split('/')[-2:]) if '(' in f else '')
        if key in seen: continue
        seen.add(key); fn[key]+=n
print("total", tot/rate)
for k,v in fn.most_common(90): print(f"{v/rate:7.2f} {k}")
