"""Tournament selection in Python: the course assignment's Python track (docs/course/python.md).

THIS IS THE STUDENT'S FILE. survivors() below is a placeholder that keeps the first half of the
population and draws nothing, like the C++ stub (src/evo/plugins/tournament_selection.cpp): it
runs, and `tools/grade --python docs/course/python/tournament.py` reports where its results first
leave the golden. Replace its body with tournament selection exactly as docs/course/assignment.md
specifies (tournament size, the order of the draws, ties).
"""
import math  # noqa: F401  (math.isnan, for your code)

TOURNAMENT_SIZE = 3  # contestants drawn per tournament (for your code)


def survivors(pop, rng):
    """pop: the evaluated population in order, a list of erl2d.Individual (.id, .age, .fitness;
    fitness is a float, NaN for a failed evaluation). rng: the generation's selection stream; draw
    from it only with rng.below(n), a uniform int in [0, n). Return the survivors' indices
    (positions in pop, not ids), ascending, as a list of ints."""
    # TODO(student): replace this placeholder (it keeps individuals 0 .. ceil(n/2) - 1).
    return list(range((len(pop) + 1) // 2))
