# Generator for the shipped formation files (kept outside formations/, which holds data only).
import math
import pathlib

# formations/ of the checkout this script is in, wherever that is.
FORMATIONS = pathlib.Path(__file__).resolve().parent.parent / "formations"
ROLES = [(1,"Goalie","G",1),(2,"CenterBackL","DF",3),(3,"CenterBackR","DF",2),(4,"SideBackL","DF",5),
         (5,"SideBackR","DF",4),(6,"DefensiveHalf","MF",6),(7,"OffensiveHalfL","MF",8),(8,"OffensiveHalfR","MF",7),
         (9,"SideForwardL","FW",10),(10,"SideForwardR","FW",9),(11,"CenterForward","FW",11)]
BASE_Y = {1:0,2:-7,3:7,4:-20,5:20,6:0,7:-12,8:12,9:-22,10:22,11:0}
LINE = {2:"d",3:"d",4:"d",5:"d",6:"h",7:"m",8:"m",9:"f",10:"f",11:"f"}
XS = [-52.5,-42,-30,-18,-6,6,18,30,42,52.5]
YS = [0,17,34]
def clamp(v,a,b): return max(a,min(b,v))

def model(bx, by, back=0.0, width=1.0, ky=1.0):
    d = clamp(0.5*bx - 14 + back, -42, 10)
    h = clamp(0.55*bx - 8 + back, -38, 22)
    m = clamp(0.55*bx - 1 + back, -32, 30)
    f = clamp(0.6*bx + 10 + back, -14, 42)
    xs = {"d": d, "h": h, "m": m, "f": f}
    kys = {"d": 0.35, "h": 0.5, "m": 0.45, "f": 0.35}
    out = {}
    for u in range(2, 12):
        ln = LINE[u]
        x = xs[ln] + (2.0 if u in (4,5) else 0.0) + (-1.5 if u == 11 and False else 0.0)
        if u in (9, 10): x -= 2.0
        y = BASE_Y[u]*width + by*kys[ln]*ky
        out[u] = (x, y)
    gx = clamp(-50 + 0.04*(bx+52.5), -50, -46)
    out[1] = (gx, clamp(0.12*by, -5, 5))
    return out

def before_kick_off(bx, by):
    return {1:(-49,0),2:(-20,-6),3:(-20,6),4:(-18,-18),5:(-18,18),6:(-15,0),
            7:(-8,-11),8:(-8,11),9:(-2,-24),10:(-2,24),11:(-9.6,0)}

def setplay_opp(bx, by):
    out = model(bx, by, back=-5.0, width=0.85)
    res = {}
    for u,(x,y) in out.items():
        dx, dy = x-bx, y-by
        dd = math.hypot(dx, dy)
        if u != 1 and dd < 10.5:
            if dd < 1e-6: dx, dy, dd = -1.0, 0.0, 1.0
            x, y = bx + dx/dd*10.5, by + dy/dd*10.5
        res[u] = (x, y)
    return res

def finish(p):
    return {u: (round(clamp(x,-52,52),1), round(clamp(y,-33.5,33.5),1)) for u,(x,y) in p.items()}

KINDS = {
 "before-kick-off": ("before-kick-off", before_kick_off, "Kick-off positions: all in the own half and outside the centre circle (9.15 m), independent of the ball."),
 "normal": ("normal", lambda bx,by: model(bx,by), "4-3-3 for normal play: lines follow the ball in x, shift towards its side in y."),
 "defense": ("defense", lambda bx,by: model(bx,by,back=-5,width=0.8,ky=1.1), "4-3-3 when the opponent has the ball: 5 m deeper, narrower, shifted further towards the ball."),
 "offense": ("offense", lambda bx,by: model(bx,by,back=5,width=1.15,ky=0.9), "4-3-3 when we have the ball: 5 m higher and wider."),
 "setplay-our": ("setplay-our", lambda bx,by: model(bx,by,back=3,width=1.2,ky=0.8), "Our free kicks, kick-ins, corners and goal kicks: high and wide to offer passes."),
 "setplay-opp": ("setplay-opp", setplay_opp, "Opponent set plays: deep and compact, every field player at least 10.5 m from the ball at the samples."),
}
for fname,(name,fn,desc) in KINDS.items():
    lines = [f"# {desc}", "# Generated from a parametric model; edit freely (format: README.md).", "",
             "unison-formation 1", f"name {name}", "method delaunay", "symmetry mirror-y", "",
             "#    unum name            type mirror"]
    for u,n,t,m in ROLES:
        lines.append(f"role {u:>3} {n:<16} {t:<4} {m}")
    lines += ["", "# ball x y  ->  x y of roles 1..11 (own frame, attacking +x) [m]"]
    for bx in XS:
        for by in YS:
            p = finish(fn(bx,by))
            homes = "  ".join(f"{p[u][0]:g} {p[u][1]:g}" for u in range(1,12))
            lines.append(f"sample {bx:g} {by:g} -> {homes}")
    open(FORMATIONS / f"{fname}.conf", "w").write("\n".join(lines)+"\n")
print("ok")
