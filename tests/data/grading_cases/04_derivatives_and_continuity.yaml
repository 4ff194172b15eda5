# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 04_derivatives_and_continuity
exercises:
  - answer_id: 04_derivatives_and_continuity-ex1-answer
    # the closed form with the sign (-1)^j instead of (-1)^(r-j): right for even r only.
    wrong_but_visible: |
      def finite_differences(points, r):
          P = [np.array(p, dtype=object) for p in points]
          return [sum(sp.binomial(r, j) * (-1) ** j * P[i + j] for j in range(r + 1)) for i in range(len(P) - r)]
  - answer_id: 04_derivatives_and_continuity-ex2-answer
    # the factor C(n, r) * r instead of n!/(n - r)!: equal for r = 1, and for n = 3, r = 2 by chance.
    wrong_but_visible: |
      def derivative_at(points, t, r):
          row = [np.array(p, dtype=object) for p in points]
          n = len(row) - 1
          if r > n:
              return row[0] * 0
          for _ in range(r):
              row = [row[i + 1] - row[i] for i in range(len(row) - 1)]
          while len(row) > 1:
              row = [(1 - t) * row[i] + t * row[i + 1] for i in range(len(row) - 1)]
          return sp.binomial(n, r) * r * row[0]
  - answer_id: 04_derivatives_and_continuity-ex3-answer
    # the conditions for equal interval lengths: collinear, but C^0 only on [-5, -1] and [-1, 2].
    wrong_but_visible: |
      b1_c1 = [5, -1]
      b2_c2 = [6, -5]
  - answer_id: 04_derivatives_and_continuity-ex4-answer
    # the signed curvature: right where the curve turns counter-clockwise, negative elsewhere.
    wrong_but_visible: |
      def curvature_at(points, t):
          d1 = bezier.derivative(points, t, 1)
          d2 = bezier.derivative(points, t, 2)
          return (d1[0] * d2[1] - d1[1] * d2[0]) / (d1[0] ** 2 + d1[1] ** 2) ** sp.Rational(3, 2)
  - answer_id: 04_derivatives_and_continuity-ex5-answer
    # the last column is not updated between steps: every new value repeats the first one.
    wrong_but_visible: |
      def next_values(values, k):
          row, last_column = list(values), []
          while row:
              last_column.append(row[-1])
              row = [row[i + 1] - row[i] for i in range(len(row) - 1)]
          new = []
          for _ in range(k):
              column = list(last_column)
              for j in range(len(column) - 2, -1, -1):
                  column[j] = column[j] + column[j + 1]
              new.append(column[0])
          return new
  - answer_id: 04_derivatives_and_continuity-ex6-answer
    # q_i = (p_0 + ... + p_i)/(n + 1) in the middle: right length, q_0 and area, wrong interior coefficients.
    wrong_but_visible: |
      def integral_coefficients(p):
          n = len(p) - 1
          return [0] + [sum(p[:i + 1]) / Q(n + 1) for i in range(1, n + 1)] + [sum(p) / Q(n + 1)]
  - answer_id: 04_derivatives_and_continuity-ex7-answer
    # a true statement: q'(joint) = n(q_1 - q_0)/h_R can be matched by choosing h_R.
    wrong_but_visible: |
      false_claim = "c"
