"""Deliberately wrong Python tournament selections, for the Python track's grading test
(tests/course/python_grade_test.sh): each breaks one rule of docs/course/assignment.md, chosen by
the environment variable ERL2D_WRONG_TOURNAMENT ("none" or unset: the rule as stated), as
wrong_tournaments.cpp does for C++. Instructor side: it contains a solution.
  older-wins           on equal fitness the older wins
  nan-gt               fitness compared with plain != and > (a NaN is never beaten)
  without-replacement  a contestant cannot be drawn twice in a tournament
  swap-pop             the winner removed by swapping it with the last of remaining
  size-2               2 contestants per tournament
  unsorted             the survivors in the order they won
  nan-as-inf           NaN ranked as -inf (so it ties with -inf instead of losing)
  constant             the first (n + 1) // 2 indices, no selection at all
  ties-by-id           on equal fitness and age the lower .id wins, not the lower index
"""
import math
import os

VERSION = os.environ.get("ERL2D_WRONG_TOURNAMENT", "none")


def _beats(pop, a, b):
    fa, fb = pop[a].fitness, pop[b].fitness
    if VERSION == "nan-gt":
        if fa != fb:
            return fa > fb
    else:
        if VERSION == "nan-as-inf":
            fa = -math.inf if math.isnan(fa) else fa
            fb = -math.inf if math.isnan(fb) else fb
        if math.isnan(fa) != math.isnan(fb):
            return math.isnan(fb)  # the rule: NaN below every number, -inf included
        if not math.isnan(fa) and fa != fb:
            return fa > fb
    if pop[a].age != pop[b].age:
        return pop[a].age > pop[b].age if VERSION == "older-wins" else pop[a].age < pop[b].age
    if VERSION == "ties-by-id":
        return pop[a].id < pop[b].id
    return a < b


def survivors(pop, rng):
    if VERSION == "constant":
        return list(range((len(pop) + 1) // 2))
    remaining = list(range(len(pop)))
    chosen = []
    size = 2 if VERSION == "size-2" else 3
    while len(chosen) < (len(pop) + 1) // 2:
        pool = list(range(len(remaining)))  # positions not drawn yet (without-replacement)

        def draw():
            if VERSION == "without-replacement":
                return pool.pop(rng.below(len(pool)))
            return rng.below(len(remaining))

        winner_pos = draw()
        for _ in range(1, size):
            if VERSION == "without-replacement" and not pool:
                break
            pos = draw()
            if _beats(pop, remaining[pos], remaining[winner_pos]):
                winner_pos = pos
        chosen.append(remaining[winner_pos])
        if VERSION == "swap-pop":
            remaining[winner_pos] = remaining[-1]
            remaining.pop()
        else:
            del remaining[winner_pos]
    return chosen if VERSION == "unsorted" else sorted(chosen)
