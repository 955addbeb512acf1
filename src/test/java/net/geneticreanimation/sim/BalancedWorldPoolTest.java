package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.jbox2d.common.Rot;
import org.jbox2d.common.Vec2;
import org.junit.jupiter.api.Test;

/** The world's pool hands out distinct scratch objects, as many as asked, and takes back a leak between steps. */
class BalancedWorldPoolTest {
    @Test
    void moreRotationsThanJbox2dsPoolHoldsCanBeTakenAndALeakIsGivenBackBetweenSteps() {
        BalancedWorldPool pool = new BalancedWorldPool();
        List<Rot> taken = new ArrayList<>();
        // jbox2d's own pool holds 100: the rope joint's leak of two a step ran it dry after 50 steps.
        for (int k = 0; k < 150; k++) {
            taken.add(pool.popRot());
        }
        java.util.Set<Rot> distinct = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
        distinct.addAll(taken);
        assertThat(distinct).as("distinct objects").hasSize(150);
        pool.balance();
        assertThat(pool.popRot()).as("the first again, once the step is over").isSameAs(taken.get(0));
    }

    @Test
    void vectorsComeSinglyOrInArraysFromOneStack() {
        BalancedWorldPool pool = new BalancedWorldPool();
        Vec2 first = pool.popVec2();
        Vec2[] three = pool.popVec2(3);
        assertThat(three).hasSize(3);
        // Vec2 compares by value: these are all zero, so compare the objects themselves.
        assertThat(three[0]).isNotSameAs(first).isNotSameAs(three[1]).isNotSameAs(three[2]);
        assertThat(three[1]).isNotSameAs(first).isNotSameAs(three[2]);
        pool.pushVec2(4);
        assertThat(pool.popVec2()).isSameAs(first);
        pool.pushVec2(1);
        assertThatThrownBy(() -> pool.pushVec2(1)).isInstanceOf(IllegalStateException.class);
    }
}
