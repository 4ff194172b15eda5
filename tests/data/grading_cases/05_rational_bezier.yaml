# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 05_rational_bezier
exercises:
  - answer_id: 05_rational_bezier-ex1-answer
    # the factors t and 1 - t swapped: right at t = 1/2 only (it evaluates the curve at 1 - t with reversed roles).
    wrong_but_visible: |
      def rational_point(points, weights, t):
          level = [np.array(p, dtype=object) for p in points]
          w = list(weights)
          while len(level) > 1:
              new_w = [t * w[i] + (1 - t) * w[i + 1] for i in range(len(w) - 1)]
              level = [(t * w[i] * level[i] + (1 - t) * w[i + 1] * level[i + 1]) / new_w[i] for i in range(len(new_w))]
              w = new_w
          return level[0], w[0]
  - answer_id: 05_rational_bezier-ex2-answer
    # the weight of the quarter circle, cos 45°, instead of cos 60°: between 0 and 1, but not this arc.
    wrong_but_visible: |
      w1_arc = sp.sqrt(2) / 2
  - answer_id: 05_rational_bezier-ex3-answer
    # b = sqrt(w0/wn) instead of the n-th root: right for quadratics only.
    wrong_but_visible: |
      def standard_form(weights):
          w = [sp.sympify(x) for x in weights]
          b = sp.sqrt(w[0] / w[-1])
          return [sp.radsimp(w[i] * b**i / w[0]) for i in range(len(w))]
  - answer_id: 05_rational_bezier-ex4-answer
    # the positions of the triangle written out for a quadratic: right for degree 2 only.
    wrong_but_visible: |
      def split_rational(points, weights, alpha):
          P, W = rational.rational_de_casteljau_levels(points, weights, alpha)
          left = ([P[0][0], P[1][0], P[2][0]], [W[0][0], W[1][0], W[2][0]])
          right = ([P[2][0], P[1][1], P[0][2]], [W[2][0], W[1][1], W[0][2]])
          return left, right
  - answer_id: 05_rational_bezier-ex5-answer
    # compares w1 with 1, which is the rule only when w0 = w2 = 1.
    wrong_but_visible: |
      def conic_kind(weights):
          w1 = sp.sympify(weights[1])
          if w1 < 1:
              return "ellipse"
          if w1 == 1:
              return "parabola"
          return "hyperbola"
  - answer_id: 05_rational_bezier-ex6-answer
    # a true statement: the end tangent with the ratio w1/w0 (Bensid §3.5.3 corrected).
    wrong_but_visible: |
      false_claim = "c"
