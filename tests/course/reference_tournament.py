"""The reference solution of the course assignment's Python track (docs/course/python.md):
tournament selection exactly as docs/course/assignment.md states it, the Python twin of
reference_tournament.cpp. Instructor side (tests/course/ is not in the student's kit);
tests/course/python_grade_test.sh grades it at full marks."""
import math

TOURNAMENT_SIZE = 3  # contestants drawn per tournament


def _beats(pop, a, b):
    """Whether index a beats index b: higher fitness (a NaN below every number, -inf too; two NaNs
    equal), then lower age, then lower index."""
    fa, fb = pop[a].fitness, pop[b].fitness
    if math.isnan(fa) != math.isnan(fb):
        return math.isnan(fb)
    if not math.isnan(fa) and fa != fb:
        return fa > fb
    if pop[a].age != pop[b].age:
        return pop[a].age < pop[b].age
    return a < b


def survivors(pop, rng):
    remaining = list(range(len(pop)))  # not yet selected, ascending
    chosen = []
    while len(chosen) < (len(pop) + 1) // 2:
        winner_pos = rng.below(len(remaining))
        for _ in range(1, TOURNAMENT_SIZE):
            pos = rng.below(len(remaining))
            if _beats(pop, remaining[pos], remaining[winner_pos]):
                winner_pos = pos
        chosen.append(remaining.pop(winner_pos))
    return sorted(chosen)
