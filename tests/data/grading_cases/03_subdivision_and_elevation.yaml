# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 03_subdivision_and_elevation
exercises:
  - answer_id: 03_subdivision_and_elevation-ex1-answer
    # the weights tau and 1 - tau swapped: right at tau = 1/2 only (it splits at 1 - tau).
    wrong_but_visible: |
      def subdivide_at(points, tau):
          level = [np.array(p, dtype=object) for p in points]
          left, right = [level[0]], [level[-1]]
          while len(level) > 1:
              level = [tau * level[i] + (1 - tau) * level[i + 1] for i in range(len(level) - 1)]
              left.append(level[0])
              right.append(level[-1])
          return left, right[::-1]
  - answer_id: 03_subdivision_and_elevation-ex2-answer
    # alpha_i = i/4 written in: right for cubics only.
    wrong_but_visible: |
      def elevate_once(points):
          P = [np.array(p, dtype=object) for p in points]
          n = len(P) - 1
          return [P[0]] + [sp.Rational(i, 4) * P[i - 1] + (1 - sp.Rational(i, 4)) * P[i] for i in range(1, n + 1)] + [P[n]]
  - answer_id: 03_subdivision_and_elevation-ex3-answer
    # the second cut at b in the parameter of the piece [a, 1] instead of (b - a)/(1 - a): right when a = 0.
    wrong_but_visible: |
      def segment(points, a, b):
          from_a = bezier.subdivide(points, Q(a))[1]
          return list(bezier.subdivide(from_a, Q(b))[0])
  - answer_id: 03_subdivision_and_elevation-ex4-answer
    # the middle control point repeated: right ends, not the same curve.
    wrong_but_visible: |
      cubic_points = [[0, 0], [3, 6], [3, 6], [6, 0]]
  - answer_id: 03_subdivision_and_elevation-ex5-answer
    # no degree elevation: the points are paired off as they come (right for equal degrees only).
    wrong_but_visible: |
      def distance_bound(P, Q):
          return sp.sqrt(max(sum((a - b) ** 2 for a, b in zip(p, q)) for p, q in zip(P, Q)))
  - answer_id: 03_subdivision_and_elevation-ex6-answer
    # a true statement: P_2^* = (2/4) P_1 + (2/4) P_2 is the midpoint.
    wrong_but_visible: |
      false_claim = "b"
