# Worked examples and errata of chapter 04 (differences, derivatives, hodograph, continuity, endpoint
# curvature, integration, forward differencing). Schema: course_lib/worked_examples.py.

# ---------------------------------------------------------------- Bensid §2.5, définition 2.1
- id: bensid-def2.1-difference-range
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.5, définition 2.1"
  chapter: 04_derivatives_and_continuity
  label: "how many Δb_i = b_{i+1} - b_i for n + 1 = 4 points"
  what: >-
    Définition 2.1 defines Δb_i = b_{i+1} - b_i "pour i = 0, …, n"; for i = n the point b_{n+1} does not
    exist. Value: the number of first differences of the four points of exemple 2.3.
  text_says: "Δb_i = b_{i+1} - b_i pour : i = 0, …, n"
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]]}
  compute: "len(bezier.forward_differences(b, 1))"
  text_value: 4
  tolerance: 0
  erratum:
    kind: index
    correct: 3
    note: the range must be i = 0, …, n - 1 (n differences of n + 1 points), as théorème 2.1 then uses.
    correct_says: "Δb_i = b_{i+1} - b_i pour i = 0, …, n - 1"
    evidence: "sum(1 for i in range(len(b)) if i + 1 < len(b))"
    evidence_note: the indices i in 0..n for which b_{i+1} exists
- id: bensid-def2.1-recurrence
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.5, définition 2.1"
  chapter: 04_derivatives_and_continuity
  label: "Δ^2 b_0 of exemple 2.3 by the printed recurrence"
  what: >-
    The printed recurrence Δ^r b_j = Δ^r b_{j+1} - Δ^{r-1} b_j ("pour r = 1") has Δ^r on both sides.
    Value: Δ^2 b_0 for the points of exemple 2.3. The printed right-hand side, Δ^2 b_1 - Δ^1 b_0 =
    (0, -12) - (2, 4), gives (-2, -16); the true second difference is (2, 0).
  text_says: "Δ^r b_j = Δ^r b_{j+1} - Δ^{r-1} b_j pour r = 1, Δ^0 b_j = b_j"
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]]}
  compute: "bezier.forward_differences(b, 2)[0]"
  text_value: [-2, -16]
  tolerance: 0
  erratum:
    kind: formula
    correct: [2, 0]
    note: >-
      the recurrence is Δ^r b_j = Δ^{r-1} b_{j+1} - Δ^{r-1} b_j for r ≥ 1 (the proof of the closed form
      uses exactly this, Δ^{r+1} b_i = Δ^r b_{i+1} - Δ^r b_i).
    correct_says: "Δ^r b_j = Δ^{r-1} b_{j+1} - Δ^{r-1} b_j pour r ≥ 1, Δ^0 b_j = b_j"
    evidence: "sum(sympy.binomial(2, j) * (-1) ** (2 - j) * np.array(b[j]) for j in range(3))"
    evidence_note: the closed form Δ^r b_i = Σ_j C(r, j) (-1)^{r-j} b_{i+j} with r = 2, i = 0
- id: bensid-2.5-closed-form
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.5"
  chapter: 04_derivatives_and_continuity
  label: "Δ^r b_i = Σ_j C(r, j) (-1)^{r-j} b_{i+j}, r = 0..3"
  what: The closed form of the generalized differences against the recurrence, for every r and i (points of exemple 2.3).
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]]}
  compute: >-
    all(list(bezier.forward_differences(b, r)[i]) == list(sum(sympy.binomial(r, j) * (-1) ** (r - j) * np.array(b[i + j])
    for j in range(r + 1))) for r in range(4) for i in range(4 - r))
  text_value: true
  tolerance: 0
  erratum: null
- id: bensid-thm2.1-derivative
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.5, théorème 2.1"
  chapter: 04_derivatives_and_continuity
  label: "[b^n(t)]' = Σ n Δb_i B_{i,n-1}(t), symbolic cubic"
  what: Théorème 2.1 for a symbolic cubic, against sympy's derivative of the Bernstein form.
  inputs: {b: [b0, b1, b2, b3]}
  compute: >-
    sympy.expand(sum(3 * d * bernstein.bernstein(i, 2, t) for i, d in enumerate(bezier.forward_differences(b, 1)))
    - sympy.diff(bezier.bernstein_sum(b, t), t))
  text_value: 0
  tolerance: 0
  erratum: null
- id: bensid-cor2.1-second
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.5, corollaire 2.1, (2.2)"
  chapter: 04_derivatives_and_continuity
  label: "d^2/dt^2 b^3 = 3!/1! Σ Δ^2 b_i B_{i,1}(t)"
  what: The second derivative of the cubic of exemple 2.3 as a degree-1 curve, and sympy's second derivative.
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]]}
  compute: "[sympy.expand(v) for v in bezier.bernstein_sum(bezier.derivative_points(b, 2), t)]"
  text_value: ["12 - 12*t", "-72*t"]
  tolerance: 0
  implied: true
  erratum: null
- id: bensid-cor2.2
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, corollaire 2.2, (2.3)"
  chapter: 04_derivatives_and_continuity
  label: "d^r/dt^r b^n(t) = n!/(n-r)! Δ^r b_0^{n-r}(t), symbolic cubic, r = 1, 2, 3"
  what: Corollaire 2.2 for a symbolic cubic and every r, against sympy's derivatives.
  inputs: {b: [b0, b1, b2, b3]}
  compute: >-
    all(sympy.expand(sympy.factorial(3) / sympy.factorial(3 - r) * bezier.forward_differences(bezier.de_casteljau_levels(b, t)[3 - r], r)[0]
    - sympy.diff(bezier.bernstein_sum(b, t), t, r)) == 0 for r in (1, 2, 3))
  text_value: true
  tolerance: 0
  erratum: null

# ---------------------------------------------------------------- Bensid §2.6, exemple 2.3
- id: bensid-ex2.3-m1-differences
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (première méthode)"
  chapter: 04_derivatives_and_continuity
  label: "b_i, Δb_i, Δ^2 b_i"
  what: The difference table of b_0 = (1, 1), b_1 = (3, 5), b_2 = (7, 9), b_3 = (11, 1), up to Δ^2.
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]]}
  compute: "[bezier.forward_differences(b, r) for r in range(3)]"
  text_value:
    - [[1, 1], [3, 5], [7, 9], [11, 1]]
    - [[2, 4], [4, 4], [4, -8]]
    - [[2, 0], [0, -12]]
  tolerance: 0
  erratum: null
- id: bensid-ex2.3-m1-label
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (première méthode)"
  chapter: 04_derivatives_and_continuity
  label: "the points the first method differences"
  what: >-
    The first method announces "les differences finies Δ^2 b_i^1", but the table it prints differences
    the control points b_i themselves (Δ^2 b_i^1 belongs to the second method). Computed: whose
    differences the printed row (2, 4), (4, 4), (4, -8) is.
  text_says: "On commence par calculer les differences finies Δ^2 b_i^1"
  value_type: text
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]], row: [[2, 4], [4, 4], [4, -8]]}
  compute: "'b_i' if list(map(list, bezier.forward_differences(b, 1))) == row else 'b_i^1'"
  text_value: b_i^1
  tolerance: 0
  erratum:
    kind: index
    correct: b_i
    note: the first method computes Δ^2 b_i (of the control points), then runs de Casteljau on them.
    correct_says: "On commence par calculer les differences finies Δ^2 b_i"
    evidence: >-
      'b_i^1' if list(map(list, bezier.forward_differences(bezier.de_casteljau_levels(b, Q('0.5'))[1], 1))) == row else 'b_i'
    evidence_note: the differences of the level-1 points b_i^1(0.5) are (3, 4), (4, -2), not the printed row
- id: bensid-ex2.3-m1-casteljau
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (première méthode)"
  chapter: 04_derivatives_and_continuity
  label: "de Casteljau of (2, 0), (0, -12) at t = 0.5"
  what: De Casteljau's algorithm on the second differences, a degree-1 curve, at t = 0.5.
  inputs: {d: [[2, 0], [0, -12]], s: "0.5"}
  compute: "bezier.de_casteljau_levels(d, s)"
  text_value: [[[2, 0], [0, -12]], [[1, -6]]]
  tolerance: 0
  erratum: null
- id: bensid-ex2.3-factor
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3"
  chapter: 04_derivatives_and_continuity
  label: "the factor n!/(n-r)! for n = 3, r = 2"
  what: The text multiplies by "3!"; the factor of (2.2) and (2.3) is n!/(n-r)! = 3!/1!, the same number 6.
  inputs: {n: 3, r: 2}
  compute: "sympy.factorial(n) / sympy.factorial(n - r)"
  text_value: 6
  tolerance: 0
  erratum: null
- id: bensid-ex2.3-m1-result
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (première méthode)"
  chapter: 04_derivatives_and_continuity
  label: "d^2/dt^2 b^3(0.5), first method"
  what: Differences first, then de Casteljau, then the factor 6.
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]], s: "0.5"}
  compute: "bezier.derivative(b, s, 2, method='differences-first')"
  text_value: [6, -36]
  tolerance: 0
  erratum: null
- id: bensid-ex2.3-m2-level1
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (seconde méthode)"
  chapter: 04_derivatives_and_continuity
  label: "b_i^1(0.5)"
  what: The first de Casteljau level of the cubic of exemple 2.3 at t = 0.5.
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]], s: "0.5"}
  compute: "bezier.de_casteljau_levels(b, s)[:2]"
  text_value:
    - [[1, 1], [3, 5], [7, 9], [11, 1]]
    - [[2, 3], [5, 7], [9, 5]]
  tolerance: 0
  erratum: null
- id: bensid-ex2.3-m2-differences
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (seconde méthode)"
  chapter: 04_derivatives_and_continuity
  label: "b_i^1, Δb_i^1, Δ^2 b_0^1"
  what: The differences of the level-1 points (2, 3), (5, 7), (9, 5).
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]], s: "0.5"}
  compute: "[bezier.forward_differences(bezier.de_casteljau_levels(b, s)[1], r) for r in range(3)]"
  text_value:
    - [[2, 3], [5, 7], [9, 5]]
    - [[3, 4], [4, -2]]
    - [[1, -6]]
  tolerance: 0
  erratum: null
- id: bensid-ex2.3-m2-result
  seed: 002_53639c3e11faf8c4.txt
  text: Bensid
  section: "§2.6, exemple 2.3 (seconde méthode)"
  chapter: 04_derivatives_and_continuity
  label: "d^2/dt^2 b^3(0.5), second method"
  what: De Casteljau first (to level n - r = 1), then the differences, then the factor 6.
  inputs: {b: [[1, 1], [3, 5], [7, 9], [11, 1]], s: "0.5"}
  compute: "bezier.derivative(b, s, 2, method='casteljau-first')"
  text_value: [6, -36]
  tolerance: 0
  erratum: null
