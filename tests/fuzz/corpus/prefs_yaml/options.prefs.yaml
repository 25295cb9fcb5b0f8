propositions: [a, b, c]
formulas: {fa: "F a & X b", fb: "G (a -> WX b)", fc: "a U (b R c)", fd: "last | !a <-> GF c"}
preferences: ["fa > fb >= fc", "fa <> fd"]
semantics: AA
complete: incomparable
alphabet: [[a], [], [b, c]]
