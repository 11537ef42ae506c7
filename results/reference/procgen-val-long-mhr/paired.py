import csv, random, statistics as st, sys
d=sys.argv[1]
rows=list(csv.DictReader(open(d+'/episodes.csv')))
t=list(csv.DictReader(open(d+'/timing.csv')))
by={}; tb={}
for r in rows: by.setdefault(r['config'],{})[r['episode_id']]=r
for r in t: tb.setdefault(r['config'],{})[r['episode_id']]=r
ids=sorted(by['frontier'])
def boot(x,seed=0):
    rng=random.Random(seed); n=len(x); m=[]
    for _ in range(2000): m.append(sum(x[rng.randrange(n)] for _ in range(n))/n)
    m.sort(); return sum(x)/n, m[50], m[1949]
for c in by:
    if c=='frontier': continue
    for k in ['success','spl']:
        x=[float(by[c][i][k])-float(by['frontier'][i][k]) for i in ids]
        print(c,k,'paired diff vs frontier: %.3f [%.3f, %.3f]'%boot(x))
for c in by:
    steps=sum(int(tb[c][i]['steps']) for i in ids)
    parts={k: 1000*sum(float(tb[c][i][k]) for i in ids)/steps for k in ['agent_s','eam_s','reasoning_s','mapping_s','planning_s']}
    tot=lambda i: float(tb[c][i]['agent_s'])+float(tb[c][i]['render_s'])+float(tb[c][i]['physics_s'])
    slow=max(ids,key=tot)
    print(c,'ms/step', {k:round(v,3) for k,v in parts.items()},'slowest',slow,'%.1f s'%tot(slow))
    fr={}
    for i in ids:
        r=by[c][i]
        if r['success']!='1':
            k=r['stop_reason'] or 'out of steps'; fr[k]=fr.get(k,0)+1
    print('  failures:',fr)
    if by[c][ids[0]]['reasoner_calls']:
        calls=[int(by[c][i]['reasoner_calls']) for i in ids]
        print('  reasoner calls/episode median',st.median(calls),'max',max(calls),'failures',sum(int(by[c][i]['reasoner_failures']) for i in ids),'fallbacks',sum(int(by[c][i]['reasoner_fallbacks']) for i in ids))
