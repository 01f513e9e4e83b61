#include <gtest/gtest.h>

#include "check/classes.hpp"

namespace roadfuse::check {
namespace {

Conditions base() {
    Conditions c;
    c.layer_height_m = 0.2e-3;
    c.spacing_m = 0.45e-3;
    c.area_first_m2 = 0.08e-6;
    c.area_second_m2 = 0.08e-6;
    c.speed_m_s = 0.06;
    c.delay_s = 3.0;
    return c;
}

TEST(Classes, PairsWithinTolerancesShareAClassAndOthersDoNot) {
    const ClassTolerances t;
    Conditions a = base(), b = base();
    b.spacing_m += 0.001e-3;     // well within 0.005 mm
    b.area_first_m2 *= 1.002;    // within 2 %
    b.speed_m_s += 0.001;        // within 5 mm/s
    EXPECT_EQ(class_key(a, t), class_key(b, t));
    Conditions c = base();
    c.spacing_m += 0.02e-3;
    EXPECT_NE(class_key(a, t), class_key(c, t));
    Conditions d = base();
    d.area_second_m2 *= 1.1;
    EXPECT_NE(class_key(a, t), class_key(d, t));
    Conditions e = base();
    e.delay_s = 30.0;
    EXPECT_NE(class_key(a, t), class_key(e, t));
    Conditions f = base();
    f.on_bed = true;
    EXPECT_NE(class_key(a, t), class_key(f, t));
}

TEST(Classes, AClassIsEvaluatedAtTheMeanOfItsMembers) {
    Conditions a = base(), b = base();
    a.spacing_m = 0.4501e-3;
    b.spacing_m = 0.4503e-3;
    b.delay_s = 3.2;
    const auto classes = group_pairs({a, b}, {});
    ASSERT_EQ(classes.size(), 1u);
    EXPECT_NEAR(classes[0].conditions.spacing_m, 0.4502e-3, 1e-15);
    EXPECT_NEAR(classes[0].conditions.delay_s, 3.1, 1e-12);
}

TEST(Classes, ManyPairsFewClassesDeterministicOrder) {
    std::vector<Conditions> pairs;
    for (int i = 0; i < 100000; ++i) {
        Conditions c = base();
        c.spacing_m = (i % 2 ? 0.45e-3 : 0.50e-3) + 1e-9 * (i % 7);
        c.delay_s = 2.0 + 0.001 * (i % 100);
        pairs.push_back(c);
    }
    const auto classes = group_pairs(pairs, {});
    ASSERT_EQ(classes.size(), 2u);
    EXPECT_EQ(classes[0].pairs.front(), 0u);
    EXPECT_EQ(classes[1].pairs.front(), 1u);
    EXPECT_EQ(classes[0].pairs.size() + classes[1].pairs.size(), pairs.size());
    EXPECT_NEAR(classes[0].conditions.spacing_m, 0.50e-3 + 3e-9, 1e-11);
}

}  // namespace
}  // namespace roadfuse::check
