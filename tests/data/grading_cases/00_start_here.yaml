# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 00_start_here
exercises:
  - answer_id: 00_start_here-ex1-answer
    # a and b swapped: right at the midpoint only.
    wrong_but_visible: |
      def segment_point(a, b, u):
          return [u * ai + (1 - u) * bi for ai, bi in zip(a, b)]
  - answer_id: 00_start_here-ex2-answer
    wrong_but_visible: |
      closed_curve_forms = {"parametric"}
  - answer_id: 00_start_here-ex3-answer
    # the line through the two visible points, not the circle.
    wrong_but_visible: |
      circle_equation = (x - 2) + (y + 1) - 3
  - answer_id: 00_start_here-ex4-answer
    # |x| instead of x^2: right at x = -1, 0, 1 only.
    wrong_but_visible: |
      def parabola_point(u):
          x_u = 2 * u - 1
          return [x_u, abs(x_u)]
  - answer_id: 00_start_here-ex5-answer
    # float arithmetic: the right value, but rounded.
    wrong_but_visible: |
      exact_midpoint = [(0.1 + 0.3) / 2, (0.2 + 0.7) / 2]
