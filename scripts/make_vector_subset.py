"""Writes the compact word-vector subset the repository ships
(models/glove-subset.fvec) from the full GloVe text file that
scripts/install-vectors.sh installs.

    python3 scripts/make_vector_subset.py FULL.txt OUT.fvec [DATA_DIR]

The subset holds the 10,000 most frequent GloVe words (GloVe lists its words
by frequency), every word of the FOON's objects, states, ingredients and
containers (DATA_DIR, default ../shared/foon), of the shared recipes
(DATA_DIR/../recipes) and of the embedded example (examples/kitchen), each
with its singular or plural where GloVe has one. Each vector is stored as
its length (float32) and its direction quantised to 8 bits (x * 127 of the
unit vector): cosines differ from the full model's by less than 0.01.

Format (little-endian): b"FOONVEC1\n", u32 dimensions, u32 words, then per
word: u8 byte length, the UTF-8 bytes, f32 length, dimensions x i8.
"""
import json, os, re, struct, sys
from pathlib import Path

TOP = 10_000


def words_of(text):
    return [w for w in re.split(r"[^a-z0-9']+", text.lower()) if w]


def variants(w):
    out = {w}
    if w.endswith("ies"):
        out.add(w[:-3] + "y")
    if w.endswith("es"):
        out.add(w[:-2])
    if w.endswith("s") and not w.endswith("ss"):
        out.add(w[:-1])
    out.add(w + "s")
    out.add(w + "es")
    if w.endswith("y"):
        out.add(w[:-1] + "ies")
    return out


def vocabulary(data):
    needed = set()
    foon_files = [data / "FOON.txt", Path("examples/kitchen/foon.txt")]
    for f in foon_files:
        for line in f.read_text(encoding="utf-8", errors="replace").splitlines():
            if line[:2] in ("O\t", "S\t", "M\t"):
                needed.update(words_of(line[2:]))
    for f in [data / "kitchen.json", data / "goal_nodes.json", data / "utensils.txt",
              Path("examples/kitchen/kitchen.json"), Path("examples/kitchen/goal_nodes.json"),
              Path("examples/kitchen/utensils.txt")]:
        if f.exists():
            needed.update(words_of(f.read_text(encoding="utf-8")))
    recipes = data.parent / "recipes"
    for f in sorted(recipes.glob("*/*.json")):
        r = json.loads(f.read_text(encoding="utf-8"))
        needed.update(words_of(r.get("type", "")))
        for i in r.get("ingredients", []):
            needed.update(words_of(i.get("object", "")))
            needed.update(words_of(i.get("state", "")))
    return {v for w in needed for v in variants(w)}


def main():
    full, out = sys.argv[1], sys.argv[2]
    data = Path(sys.argv[3] if len(sys.argv) > 3 else "../shared/foon")
    needed = vocabulary(data)
    rows = []
    with open(full, encoding="utf-8") as f:
        for rank, line in enumerate(f):
            word, *xs = line.rstrip("\n").split(" ")
            if rank < TOP or word in needed:
                rows.append((word, [float(x) for x in xs]))
    dims = len(rows[0][1])
    tmp = out + ".part"
    with open(tmp, "wb") as f:
        f.write(b"FOONVEC1\n")
        f.write(struct.pack("<II", dims, len(rows)))
        for word, v in rows:
            b = word.encode("utf-8")
            if len(b) > 255:
                continue
            norm = sum(x * x for x in v) ** 0.5 or 1.0
            q = [max(-127, min(127, round(x / norm * 127))) for x in v]
            f.write(struct.pack("<B", len(b)) + b + struct.pack("<f", norm))
            f.write(struct.pack(f"<{dims}b", *q))
    os.replace(tmp, out)
    print(f"{out}: {len(rows)} words ({len(needed)} asked for), {os.path.getsize(out)} bytes")


main()
