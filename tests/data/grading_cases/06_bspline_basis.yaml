# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 06_bspline_basis
exercises:
  - answer_id: 06_bspline_basis-ex1-answer
    # N_{i,0} = 1 on the closed interval [t_i, t_{i+1}]: right between knots, wrong at every knot
    # (two degree-0 functions are 1 there, and an empty span at a repeated knot counts).
    wrong_but_visible: |
      def cox_de_boor(i, d, knots, t):
          if d == 0:
              return sp.Integer(1) if knots[i] <= t <= knots[i + 1] else sp.Integer(0)
          value = sp.Integer(0)
          left = knots[i + d] - knots[i]
          if left != 0:
              value += (t - knots[i]) / left * cox_de_boor(i, d - 1, knots, t)
          right = knots[i + d + 1] - knots[i + 1]
          if right != 0:
              value += (knots[i + d + 1] - t) / right * cox_de_boor(i + 1, d - 1, knots, t)
          return value
  - answer_id: 06_bspline_basis-ex2-answer
    # lemme 4.1 without the 0/0 = 0 convention: right for simple knots, nan for repeated ones.
    wrong_but_visible: |
      def basis_slope(i, d, knots, t):
          if d == 0:
              return sp.Integer(0)
          return (sp.Integer(d) / (knots[i + d] - knots[i]) * bspline.basis(i, d - 1, knots, t)
                  - sp.Integer(d) / (knots[i + d + 1] - knots[i + 1]) * bspline.basis(i + 1, d - 1, knots, t))
  - answer_id: 06_bspline_basis-ex3-answer
    # the last piece divided by (4 - 0)(4 - 1) = 12 / 2 instead of (t_3 - t_1)(t_3 - t_2) = 3: it still
    # vanishes at t = 4, but does not join the middle piece at t = 3.
    wrong_but_visible: |
      pieces_N02 = [t**2 / 3, (-t**2 + 4 * t - 2) / 3, (4 - t)**2 / 6]
  - answer_id: 06_bspline_basis-ex4-answer
    # the text's claim of §4.3.4: the sum is 1 on every span.
    wrong_but_visible: |
      sum_on_2_4 = sp.Integer(1)
  - answer_id: 06_bspline_basis-ex5-answer
    # the multiplicities p instead of the orders d - p.
    wrong_but_visible: |
      orders = {1: 1, 2: 2, 3: 3}
