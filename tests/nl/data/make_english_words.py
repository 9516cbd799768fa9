#!/usr/bin/env python3
"""Regenerates the word lists of include/tandem/nl/detail/english_words.hpp from Debian's
wordnet-base (WordNet 3.0): `lemmas`, the lemmas of three or more letters with a sense tagged
in SemCor (cntlist.rev), and `irregular`, the exception lists' forms of them. The code of the
header is kept as it is; the lists are rewritten in place, between the header's
`// clang-format off` and `// clang-format on`.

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


# The widest line of the table. The lists hold 168 k characters: at clang-format's 100
# columns they took 1,960 lines; at 280 the header stays under 800 lines (issue 15). The
# table sits between `// clang-format off` and `on`, so clang-format keeps these lines.
WIDTH = 280


def literal(ws):
    """The words, sorted, each followed by '|', as an array of string literals, one element per
    first letter (so no literal passes the 65,536 characters that clang's -Woverlength-strings
    and other compilers allow), each made of adjacent literals of lines up to WIDTH."""
    groups, lines, line, first = [], [], "", None
    for w in sorted(ws):
        if line and (w[0] != first or 6 + len(line) + len(w) + 1 > WIDTH):
            lines.append(f'    "{line}"')
            line = ""
            if w[0] != first:
                groups.append("\n".join(lines))
                lines = []
        first = w[0]
        line += w + "|"
    lines.append(f'    "{line}"')
    groups.append("\n".join(lines))
    return len(groups), "{{\n" + ",\n".join(groups) + ",\n}}"


def main(path):
    text = open(path).read()
    lemmas, forms = words()
    for name, ws in (("lemmas", lemmas), ("irregular", forms)):
        head = re.search(r"inline constexpr std::array<std::string_view, \d+> " + name + " =",
                         text)
        end = text.index(";", head.end())
        count, body = literal(ws)
        text = (text[:head.start()] +
                f"inline constexpr std::array<std::string_view, {count}> {name} = " + body +
                text[end:])
    open(path, "w").write(text)
    print(f"{len(lemmas)} lemmas, {len(forms)} irregular forms", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
