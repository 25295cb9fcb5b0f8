# Bob's preferences in the garden (docs/garden.md, "Preferences") as LTLf formulas with a partial order over
# them (docs/preferences.md). `poplar prefs scenarios/garden.prefs.yaml` compiles them to a PDFA isomorphic to the
# hand-written scenarios/garden.pdfa.yaml: 6 states, 4 classes.
propositions: [tulip, daisy, orchid]
alphabet: singletons  # the bee is on at most one flower at a time
formulas:
  p1: "(!daisy & !orchid) U (tulip & F (daisy | orchid))"  # tulips first, then another kind
  # a daisy or an orchid first, then another kind
  p2: "(!tulip & !orchid) U (daisy & F (tulip | orchid)) | (!tulip & !daisy) U (orchid & F (tulip | daisy))"
  p3: "F tulip & G (!daisy & !orchid)"  # only tulips
  p4: "G (!tulip & !orchid) | G (!tulip & !daisy)"  # nothing, or only daisies, or only orchids
preferences:
  - "p1 > p2"
  - "p1 > p3"
  - "p2 > p4"
  - "p3 > p4"
semantics: MaxAE
complete: minimal
