# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 08_nurbs
exercises:
  - answer_id: 08_nurbs-ex1-answer
    # the span is the last r with t_r <= t, without the rule for the right end of the domain:
    # right inside the domain, an index error at t = t_{m-d}.
    wrong_but_visible: |
      def nurbs_point(points, weights, knots, degree, t):
          U, d = list(knots), degree
          r = max(k for k in range(len(U) - 1) if U[k] <= t)
          b = {i: np.array(points[i], dtype=object) for i in range(r - d, r + 1)}
          w = {i: weights[i] for i in range(r - d, r + 1)}
          for j in range(1, d + 1):
              new_b, new_w = {}, {}
              for i in range(r - d + j, r + 1):
                  alpha = (t - U[i]) / (U[i + d - j + 1] - U[i])
                  new_w[i] = (1 - alpha) * w[i - 1] + alpha * w[i]
                  new_b[i] = ((1 - alpha) * w[i - 1] * b[i - 1] + alpha * w[i] * b[i]) / new_w[i]
              b, w = new_b, new_w
          return b[r]
  - answer_id: 08_nurbs-ex2-answer
    # twelve clamped knots, but equally spaced simple interior knots: not a circle.
    wrong_but_visible: |
      nine_knots = [0, 0, 0] + [sp.Rational(k, 7) for k in range(1, 7)] + [1, 1, 1]
  - answer_id: 08_nurbs-ex3-answer
    # the weights forgotten: the N_{i,d} also sum to 1 and vanish outside their support.
    wrong_but_visible: |
      def rational_basis_values(degree, knots, weights, t):
          return list(bspline.basis_all(degree, knots, t))
  - answer_id: 08_nurbs-ex4-answer
    # the term -B g' of the quotient rule dropped: right only where g'(t) = 0.
    wrong_but_visible: |
      def nurbs_velocity(points, weights, knots, degree, t):
          H = rational.homogeneous(points, weights)
          value = bspline.de_boor(H, knots, degree, t)
          slope = bspline.derivative(H, knots, degree, t)
          return slope[:-1] / value[-1]
  - answer_id: 08_nurbs-ex5-answer
    # a true statement: m + 1 = n + d + 2 = 10 (the knot count of exemple 6.1 corrected).
    wrong_but_visible: |
      false_claim = "e"
