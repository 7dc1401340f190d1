import time, numpy as np, mujoco, xml.etree.ElementTree as ET, sys, copy
from edpa.envs import LiberoEnv
suite, mode = sys.argv[1], sys.argv[2]
from edpa.envs import libero_env
env=LiberoEnv((suite,0), image_size=64, cameras=())
xml=env.raw.env.model.get_xml()
if mode=="dedup":
    root=ET.fromstring(xml); asset=root.find("asset")
    def key(el): return tuple(sorted((k,v) for k,v in el.attrib.items() if k!="name"))
    for tag, ref in (("texture","texture"),("mesh","mesh")):
        seen={}; rename={}
        for t in list(asset.findall(tag)):
            k=key(t)
            if "file" in t.attrib and k in seen: rename[t.get("name")]=seen[k]; asset.remove(t)
            else: seen[k]=t.get("name")
        for el in root.iter():
            if el.get(ref) in rename and el.tag!=tag: el.set(ref, rename[el.get(ref)])
    xml=ET.tostring(root, encoding="unicode")
mujoco.mj_clearCache(mujoco.mj_getCache())
t=time.perf_counter(); m=mujoco.MjModel.from_xml_string(xml); t1=time.perf_counter()
copy.deepcopy(m); t2=time.perf_counter()
ctx=mujoco.GLContext(64,64); ctx.make_current()
t3=time.perf_counter(); con=mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_150); t4=time.perf_counter()
print(suite, mode, f"compile {t1-t:.2f} deepcopy {t2-t1:.2f} context {t4-t3:.2f}")
