#!/usr/bin/env python3
"""Regenerates the word lists of include/tandem/nl/detail/english_words.hpp from Debian's
wordnet-base (WordNet 3.0): `lemmas`, the lemmas of three or more letters with a sense tagged
in SemCor (cntlist.rev), and `irregular`, the exception lists' forms of them. The code of the
header is kept as it is; run clang-format on the header afterwards.

Usage: tests/nl/data/make_english_words.py include/tandem/nl/detail/english_words.hpp
"""
import re
import sys

WN = "/usr/share/wordnet"


def words():
    lemmas = set()
    for line in open(f"{WN}/cntlist.rev"):
        lemma = line.split()[0].split("%")[0]
        if re.fullmatch(r"[a-z]{3,}", lemma):
            lemmas.add(lemma)
    forms = set()
    for pos in ("noun", "verb", "adj", "adv"):
        for line in open(f"{WN}/{pos}.exc"):
            parts = line.split()
            if (len(parts) >= 2 and re.fullmatch(r"[a-z]{4,}", parts[0])
                    and any(p in lemmas for p in parts[1:])):
                forms.add(parts[0])
    return lemmas, forms - lemmas


def literal(ws):
    lines, line = [], '    "'
    for w in sorted(ws):
        if len(line) + len(w) + 2 > 96:
            lines.append(line + '"')
            line = '    "'
        line += w + "|"
    lines.append(line + '"')
    return "\n".join(lines)


def main(path):
    text = open(path).read()
    lemmas, forms = words()
    for name, ws in (("lemmas", lemmas), ("irregular", forms)):
        head = f"inline constexpr std::string_view {name} =\n"
        start = text.index(head) + len(head)
        end = text.index(";", start)
        text = text[:start] + literal(ws) + text[end:]
    open(path, "w").write(text)
    print(f"{len(lemmas)} lemmas, {len(forms)} irregular forms", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
