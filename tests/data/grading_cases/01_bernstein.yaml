# Wrong answers that pass the visible test of their exercise and fail the hidden one.
chapter: 01_bernstein
exercises:
  - answer_id: 01_bernstein-ex1-answer
    # t and 1 - t swapped in the recurrence: right at t = 1/2 only (the list comes out reversed).
    wrong_but_visible: |
      def bernstein_by_recurrence(n, t):
          row = [sp.Integer(1)]
          for m in range(1, n + 1):
              padded = [sp.Integer(0)] + row + [sp.Integer(0)]
              row = [t * padded[i + 1] + (1 - t) * padded[i] for i in range(m + 1)]
          return row
  - answer_id: 01_bernstein-ex2-answer
    # the degree 3 written into the binomial coefficient: right for the cubic only.
    wrong_but_visible: |
      def power_matrix(n):
          from math import comb
          return [[(-1) ** (j - i) * comb(3, j) * comb(j, i) if j >= i else 0 for j in range(n + 1)] for i in range(n + 1)]
  - answer_id: 01_bernstein-ex3-answer
    # formula (1.2): divides by t(1 - t), so it fails at t = 0 and t = 1.
    wrong_but_visible: |
      def bernstein_prime(i, n, t):
          return (i - n * t) / (t * (1 - t)) * bernstein.bernstein(i, n, t)
  - answer_id: 01_bernstein-ex4-answer
    # takes the first critical point sympy finds: wrong when t = 0 is critical, fails when there is none.
    wrong_but_visible: |
      def bernstein_maximum(k, n):
          polynomial = bernstein.bernstein(k, n, t)
          t_star = sp.solve(sp.diff(polynomial, t), t)[0]
          return t_star, polynomial.subs(t, t_star)
  - answer_id: 01_bernstein-ex5-answer
    wrong_but_visible: |
      false_claim = "b"
