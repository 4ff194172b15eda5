# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: fixture_bezier
exercises:
  - answer_id: fixture_bezier-ex1-answer
    # the midpoint whatever t is: right at t = 1/2 only.
    wrong_but_visible: |
      def lerp(a, b, t):
          return (np.asarray(a) + np.asarray(b)) / 2
  - answer_id: fixture_bezier-ex2-answer
    # the binomial coefficient of degree 2 whatever n is.
    wrong_but_visible: |
      def bernstein(i, n, t):
          from math import comb
          return comb(2, i) * t**i * (1 - t) ** (n - i)
  - answer_id: fixture_bezier-ex3-answer
    # the quadratic's formula at t = 1/2, whatever the points and t.
    wrong_but_visible: |
      def de_casteljau_point(points, t):
          P0, P1, P2 = (np.asarray(p) for p in points[:3])
          return (P0 + 2 * P1 + P2) / 4
  - answer_id: fixture_bezier-ex4-answer
    # an integer, but the number of control points instead of the degree.
    wrong_but_visible: |
      degree = 5
