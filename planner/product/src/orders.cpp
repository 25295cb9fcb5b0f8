#include "poplar/product/orders.h"

#include <algorithm>
#include <bit>
#include <string>

#include "poplar/base/errors.h"

namespace poplar::planner {

namespace {

ClassMask bit(std::uint32_t c) { return ClassMask{1} << c; }

/// down[c]: c and every class it is preferred to.
std::vector<ClassMask> downClosures(const Pdfa& pdfa) {
    std::vector<ClassMask> down(pdfa.numClasses(), 0);
    for (std::uint32_t d = 0; d < pdfa.numClasses(); ++d)
        for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c)
            if ((pdfa.upClosure(d) >> c) & 1u) down[c] |= bit(d);
    return down;
}

/// The antichains of the preference order (as masks of classes), found by extending each antichain only with
/// later classes comparable to none of its members: every antichain once, in lexicographic order of its sorted
/// class indices, the empty one not included.
class AntichainEnumerator {
  public:
    AntichainEnumerator(const Pdfa& pdfa, std::size_t limit) : pdfa_(pdfa), down_(downClosures(pdfa)), limit_(limit) {}

    std::vector<ClassMask> run() && {
        extend(0, 0, 0);
        return std::move(found_);
    }

  private:
    void extend(std::uint32_t from, ClassMask members, ClassMask comparable) {
        for (std::uint32_t c = from; c < pdfa_.numClasses(); ++c) {
            if ((comparable >> c) & 1u) continue;
            // The empty antichain is one more objective.
            if (found_.size() + 1 >= limit_)
                throw base::LimitError(
                    base::SourceLocation{pdfa_.spec().source, 0, "better"},
                    "the strong order of these preferences has more than " + std::to_string(limit_) +
                        " up-sets (objectives), the most poplar accepts; the weak and weak-star orders "
                        "have one per class");
            found_.push_back(members | bit(c));
            extend(c + 1, members | bit(c), comparable | pdfa_.upClosure(c) | down_[c]);
        }
    }

    const Pdfa& pdfa_;
    std::vector<ClassMask> down_;
    std::size_t limit_;
    std::vector<ClassMask> found_;
};

std::string joinedNames(const Pdfa& pdfa, ClassMask members) {
    std::string out;
    for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c)
        if ((members >> c) & 1u) out += (out.empty() ? "" : ",") + pdfa.classNames()[c];
    return out;
}

Objectives strongObjectives(const Pdfa& pdfa) {
    std::vector<ClassMask> antichains = AntichainEnumerator(pdfa, kMaxStrongObjectives).run();
    std::stable_sort(antichains.begin(), antichains.end(),
                     [](ClassMask a, ClassMask b) { return std::popcount(a) < std::popcount(b); });
    antichains.push_back(0);
    Objectives o;
    o.order = StochasticOrder::strong;
    for (ClassMask members : antichains) {
        ClassMask up = 0;
        for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c)
            if ((members >> c) & 1u) up |= pdfa.upClosure(c);
        o.classes.push_back(up);
        o.names.push_back(std::popcount(members) == 1 ? "up(" + joinedNames(pdfa, members) + ")"
                                                      : "up{" + joinedNames(pdfa, members) + "}");
    }
    return o;
}

}  // namespace

Objectives makeObjectives(const Pdfa& pdfa, StochasticOrder order) {
    if (order == StochasticOrder::strong) return strongObjectives(pdfa);
    // Distinct classes have distinct up- and down-closures (the preference is antisymmetric): no duplicates.
    const std::vector<ClassMask> down = downClosures(pdfa);
    Objectives o;
    o.order = order;
    for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c) {
        if (order == StochasticOrder::weak) {
            o.names.push_back(pdfa.classNames()[c]);
            o.classes.push_back(pdfa.upClosure(c));
        } else {
            o.names.push_back("not-down(" + pdfa.classNames()[c] + ")");
            o.classes.push_back(pdfa.allClasses() & ~down[c]);
        }
    }
    return o;
}

Dominance compareValues(const std::vector<double>& a, const std::vector<double>& b, double tol) {
    POPLAR_ASSERT(a.size() == b.size(), "value vectors of different length");
    Dominance d{true, false};
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] < b[i] - tol) return {};
        if (a[i] > b[i] + tol) d.strictly = true;
    }
    return d;
}

Dominance dominance(const Pdfa& pdfa, StochasticOrder order, const std::vector<double>& a, const std::vector<double>& b,
                    double tol) {
    POPLAR_ASSERT(a.size() == pdfa.numClasses() && b.size() == pdfa.numClasses(), "one probability per class");
    const Objectives o = makeObjectives(pdfa, order);
    return compareValues(o.valueOf(a), o.valueOf(b), tol);
}

Comparison compareDistributions(const Pdfa& pdfa, StochasticOrder order, const std::vector<double>& a,
                                const std::vector<double>& b, double tol) {
    const Dominance ab = dominance(pdfa, order, a, b, tol), ba = dominance(pdfa, order, b, a, tol);
    if (ab.weakly && ba.weakly) return Comparison::equal;
    if (ab.strictly) return Comparison::better;
    if (ba.strictly) return Comparison::worse;
    return Comparison::incomparable;
}

}  // namespace poplar::planner
