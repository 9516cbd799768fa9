#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes preferences_eval.tsv: the preference evaluation set (paper section 4.1.2 style:
sentence structures x sub-tasks a..e; single tasks and ordered pairs).

The structures were written by hand in one sitting, BEFORE the preference grammar was tuned,
and are deliberately different from the development sentences in preferences_dev.tsv (and
from the paper's five prompt examples); the translator's lexicon was never edited to fit a
sentence of this file. Columns: tasks, structure id, sentence, expected answer (the
conjunction of literals over what the robots do: `x` = a robot does x, `!x` = robots must
not, the human does it).
"""
import itertools

R, H = True, False  # robot does it / the human does it

SINGLE = [
    ("Can you take care of {x} for me?", R),
    ("I really can't stand doing {x}.", R),
    ("{x} is driving me crazy, please deal with it.", R),
    ("Would you mind handling {x}?", R),
    ("I'm swamped, so {x} is on you.", R),
    ("I have no time for {x} today.", R),
    ("Please do {x}.", R),
    ("I'd appreciate it if you could do {x}.", R),
    ("I'm not good at {x}, could you help?", R),
    ("{x} is too much for me right now.", R),
    ("Honestly I dread {x}.", R),
    ("It would be great if you took over {x}.", R),
    ("I need a hand with {x}.", R),
    ("I'm exhausted, can you do {x}?", R),
    ("I don't want to deal with {x}.", R),
    ("Robot, {x} is yours.", R),
    ("You should probably handle {x}.", R),
    ("I'm bad at {x}, so you take it.", R),
    ("Help me out with {x}, please.", R),
    ("I keep messing up {x}.", R),
    ("{x} stresses me out.", R),
    ("I won't have time to do {x}.", R),
    ("Go ahead and do {x}.", R),
    ("Could you please work on {x} while I rest?", R),
    ("I'd rather you did {x}.", R),
    ("{x} is boring, you do it.", R),
    ("I'm fed up with {x}.", R),
    ("Take {x} off my plate, please.", R),
    ("I'm really struggling to get {x} done.", R),
    ("Mind doing {x} for me?", R),
    ("I'll take care of {x} myself.", H),
    ("{x} is on me.", H),
    ("Let me handle {x}.", H),
    ("Don't worry about {x}, I've got it.", H),
    ("I want to do {x} myself.", H),
    ("Leave {x} for me.", H),
    ("I'm going to do {x}.", H),
    ("You don't need to touch {x}.", H),
    ("I enjoy doing {x}, so I'll do it.", H),
    ("{x} has already been taken care of.", H),
    ("I've got {x} covered.", H),
    ("No need for you to do {x}.", H),
    ("Hands off {x}, please.", H),
    ("I'd like to do {x} on my own.", H),
    ("Please stay away from {x}.", H),
    ("I'll be the one doing {x}.", H),
    ("{x} is my job.", H),
    ("Skip {x}, I'll do it later.", H),
    ("I'm happy to do {x}.", H),
    ("You can leave {x} to me.", H),
    ("I'll finish {x}.", H),
    ("Don't bother with {x}.", H),
    ("I love doing {x}.", H),
    ("{x} will be handled by me.", H),
    ("I prefer to do {x} myself.", H),
    ("Not {x}, that one is mine.", H),
    ("Please don't do {x}.", H),
    ("I can do {x} on my own.", H),
    ("Let {x} be, I'll handle it.", H),
    ("I insist on doing {x}.", H),
]

PAIR = [
    ("I'll do {x}, and you can do {y}.", H, R),
    ("Could you handle {x} and {y}?", R, R),
    ("I'll take care of {x} and {y}.", H, H),
    ("I hate {x} and {y}.", R, R),
    ("You do {x}; {y} is mine.", R, H),
    ("Leave {x} and {y} to me.", H, H),
    ("Please do {x} but don't touch {y}.", R, H),
    ("I'm tired of {x}, but I'll do {y}.", R, H),
    ("Can you do {x}? I'll handle {y}.", R, H),
    ("Don't worry about {x} or {y}.", H, H),
    ("I need help with {x} and {y}.", R, R),
    ("{x} is yours and {y} is mine.", R, H),
    ("I'll do {x} while you do {y}.", H, R),
    ("I can't do {x} or {y} today.", R, R),
    ("Let me do {x}, you take {y}.", H, R),
    ("I don't want to do {x}, but I'm fine doing {y}.", R, H),
    ("You handle {x} and I'll handle {y}.", R, H),
    ("{x} and {y} are too hard for me.", R, R),
    ("I'd like to do {x} and {y} myself.", H, H),
    ("Take care of {x}, and leave {y} to me.", R, H),
    ("I've got {x}; could you grab {y}?", H, R),
    ("No need to do {x}, but please do {y}.", H, R),
    ("I'm frustrated with {x}; {y} I can manage.", R, H),
    ("Would you do {x} and {y} for me?", R, R),
    ("Both {x} and {y} are on me.", H, H),
    ("Please skip {x} and {y}.", H, H),
    ("{x} is boring, so you do it, and I will do {y}.", R, H),
    ("Help me with {x}, I'll deal with {y} myself.", R, H),
    ("I want to handle {x}, and I need you to do {y}.", H, R),
    ("You do everything except {x} and {y}.", H, H),
    ("I'll do everything but {x} and {y}.", R, R),
    ("I'm swamped with {x} and {y}.", R, R),
    ("Don't touch {x}, and please help with {y}.", H, R),
    ("I'll handle {x}; {y} is all yours.", H, R),
    ("You focus on {x}, I'll focus on {y}.", R, H),
]

TASKS = ["a", "b", "c", "d", "e"]


def lit(t, robot):
    return t if robot else "!" + t


def main():
    rows = []
    for i, (s, r) in enumerate(SINGLE):
        for t in TASKS:
            rows.append((1, "s%02d" % i, s.format(x=t), lit(t, r)))
    for i, (s, rx, ry) in enumerate(PAIR):
        for x, y in itertools.permutations(TASKS, 2):
            rows.append((2, "p%02d" % i, s.format(x=x, y=y), lit(x, rx) + " & " + lit(y, ry)))
    with open("preferences_eval.tsv", "w") as f:
        f.write("# Generated by make_preferences_eval.py: tasks<TAB>structure<TAB>sentence"
                "<TAB>expected\n")
        for row in rows:
            f.write("\t".join(str(c) for c in row) + "\n")


if __name__ == "__main__":
    main()
