#!/usr/bin/env python3
"""Derive the food-category table of approximate retrieval from WordNet 3.0.

    apt-get install wordnet-base
    scripts/make_food_categories.py /usr/share/wordnet ../shared/foon/FOON.txt ../shared/recipes \
        > src/similar/food-categories.tsv

For every lemma of WordNet's food nouns (lexicographer file noun.food) and every
label of the FOON and of the recipes that WordNet knows as a noun, the sense
taken is the first one filed under food (then plant, then any); its category is
the nearest of CATEGORIES among its hypernyms (itself included), and its
subcategory the hypernym just below that category. `kinds` lists the lemmas of
all its hypernyms, which is how a dish is known to be of a type (a frittata is
an omelet). One line per lemma: lemma, its synset's first lemma, category, subcategory, kinds (`;`).
"""
import json
import pathlib
import re
import sys

# The categories a cook swaps within, nearest first wins (cheese before dairy
# product): chosen so that what can stand for what in a recipe shares one.
CATEGORIES = [
    "cheese", "milk", "cream", "butter", "egg", "yogurt",
    "dairy_product",
    "herb", "spice", "sweetening", "salt", "condiment", "sauce", "dressing", "flavorer",
    "vegetable", "edible_fruit", "edible_nut", "legume",
    "meat", "poultry", "fish", "seafood",
    "flour", "meal", "grain", "pasta", "noodle", "bread", "baked_goods", "starch",
    "leaven", "vegetable_oil", "oil", "fat",
    "chocolate", "sweet", "juice", "wine", "beer", "liquor", "alcohol", "coffee", "tea",
    "soft_drink", "beverage", "soup", "water", "dish", "food", "foodstuff",
]


def load(wn: pathlib.Path):
    synsets = {}
    for line in (wn / "data.noun").open(encoding="latin-1"):
        if line.startswith(" "):
            continue
        parts = line.split(" | ")[0].split()
        off, lex = parts[0], int(parts[1])
        n = int(parts[3], 16)
        words = [parts[4 + 2 * i].lower() for i in range(n)]
        gloss = line.split(" | ", 1)[1] if " | " in line else ""
        k = 4 + 2 * n
        p = int(parts[k])
        hyper = []
        for i in range(p):
            sym, target, pos = parts[k + 1 + 4 * i: k + 4 + 4 * i]
            if sym in ("@", "@i") and pos == "n":
                hyper.append(target)
        synsets[off] = (lex, words, hyper, gloss)
    index = {}
    for line in (wn / "index.noun").open(encoding="latin-1"):
        if line.startswith(" "):
            continue
        parts = line.split()
        lemma = parts[0]
        n_senses = int(parts[2])
        index[lemma] = parts[-n_senses:]
    exc = {}
    for line in (wn / "noun.exc").open(encoding="latin-1"):
        a, *b = line.split()
        if b:
            exc[a] = b[0]
    return synsets, index, exc


def ancestors(synsets, off):
    """Hypernyms breadth first, nearest first, the synset itself included."""
    out, seen, todo = [], set(), [off]
    while todo:
        nxt = []
        for o in todo:
            if o in seen:
                continue
            seen.add(o)
            out.append(o)
            nxt.extend(synsets[o][2])
        todo = nxt
    return out


def base(lemma, index, exc):
    if lemma in index:
        return lemma
    if lemma in exc and exc[lemma] in index:
        return exc[lemma]
    for suf, rep in (("ies", "y"), ("oes", "o"), ("es", ""), ("s", "")):
        if lemma.endswith(suf) and lemma[: -len(suf)] + rep in index:
            return lemma[: -len(suf)] + rep
    return None


def entry(lemma, synsets, index):
    """The first sense filed under food (then plant, then any) that reaches
    a category: its name, category, subcategory and kinds."""
    senses = index[lemma]
    lexes = [synsets[s][0] for s in senses]
    # A food sense named by the lemma itself first (cake the baked good
    # before cake the patty).
    order = [s for s, x in zip(senses, lexes) if x == 13 and synsets[s][1][0] == lemma]
    order += [s for s, x in zip(senses, lexes) if x == 13 and s not in order]
    order += [s for s, x in zip(senses, lexes) if x == 20]
    order += [s for s in senses if s not in order]
    for chosen in order:
        found = categorise(chosen, synsets, index)
        if found:
            return found
    return None


def categorise(chosen, synsets, index):
    chain = ancestors(synsets, chosen)
    words = [synsets[o][1] for o in chain]
    cat, sub = "", ""
    for i, ws in enumerate(words):
        hit = next((c for c in CATEGORIES if c in ws), None)
        if hit:
            cat = hit
            # The hypernym just below the category on the path to it.
            if i > 1:
                sub = words[i - 1][0]
            break
    if not cat:
        return None
    kinds = []
    for ws in words[1:]:
        if ws[0] not in kinds:
            kinds.append(ws[0])
        if ws[0] in ("food", "foodstuff", "nutriment"):
            break
    # The genus of a food's definition is a kind too: WordNet files a
    # frittata under dish, but defines it as "a firm omelet".
    if synsets[chosen][0] == 13:
        # Only near the definition's start, where its genus is ("a firm
        # omelet"), not "two slices of bread with a filling".
        for w in re.findall(r"[a-z]+", synsets[chosen][3].split(";")[0].lower())[:3]:
            senses = index.get(w, [])
            if senses and synsets[senses[0]][0] == 13:
                name = synsets[senses[0]][1][0]
                if name not in kinds:
                    kinds.insert(0, name)
                break
    return synsets[chosen][1][0], cat, sub, kinds


def labels_of(foon: pathlib.Path, recipes: pathlib.Path):
    out = set()
    for line in foon.open(encoding="utf-8"):
        line = line.rstrip("\n")
        if line.startswith("O\t") or line.startswith("O"):
            f = line.split("\t")
            if len(f) > 1:
                out.add(f[1].strip().lower())
        m = re.search(r"\{(.*)\}", line)
        if m:
            out.update(x.strip().lower() for x in m.group(1).split(",") if x.strip())
    for path in recipes.rglob("*.json"):
        r = json.loads(path.read_text(encoding="utf-8-sig"))
        out.add(r.get("type", "").lower())
        for i in r.get("ingredients", []):
            out.add(i.get("object", "").strip().lower())
    return {x for x in out if x}


def main():
    wn, foon, recipes = map(pathlib.Path, sys.argv[1:4])
    synsets, index, exc = load(wn)
    lemmas = {w for (lex, ws, _, _) in synsets.values() if lex == 13 for w in ws}
    for label in labels_of(foon, recipes):
        lemma = base(label.replace(" ", "_").replace("-", "_"), index, exc)
        if lemma:
            lemmas.add(lemma)
        head = base(label.split()[-1], index, exc) if label.split() else None
        if head:
            lemmas.add(head)
    print("# Food categories derived from WordNet 3.0 by scripts/make_food_categories.py.")
    print("# WordNet 3.0 Copyright 2006 by Princeton University. All rights reserved.")
    print("# Used under the WordNet 3.0 licence (permission to use, copy, modify and distribute,")
    print('# with this notice; provided "as is", without warranty): https://wordnet.princeton.edu/license-and-commercial-use')
    print("# lemma\tname\tcategory\tsubcategory\tkinds")
    for lemma in sorted(lemmas):
        if lemma not in index:
            continue
        found = entry(lemma, synsets, index)
        if not found:
            continue
        name, cat, sub, kinds = found
        print(f"{lemma.replace('_', ' ')}\t{name.replace('_', ' ')}\t{cat}\t{sub.replace('_', ' ')}\t{';'.join(k.replace('_', ' ') for k in kinds)}")


if __name__ == "__main__":
    main()
