package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The blueprint's builder starts from the original's: one component given, the rest are the original's. */
class BlueprintBuilderTest {
    @Test
    void oneComponentGivenTheRestAreTheOriginals() {
        Blueprint servo = Blueprint.builder().joint(JointKind.SERVO).build();

        assertThat(servo.joint()).isEqualTo(JointKind.SERVO);
        assertThat(servo.body()).isEqualTo(BodyDefinition.WORM);
        assertThat(servo.sensors()).isEqualTo(Sensors.ORIGINAL);
        assertThat(servo.freeNodes()).isEqualTo(1);
        assertThat(servo.evolvesBody()).isFalse();
        assertThat(servo).isEqualTo(Blueprint.ORIGINAL.forJoint(JointKind.SERVO));
        assertThat(Blueprint.builder().build()).isEqualTo(Blueprint.ORIGINAL);
        assertThat(Blueprint.ORIGINAL.brain().nodes()).isEqualTo(5);
    }

    @Test
    void aCopyKeepsWhatItIsNotToldAndTheBuilderChecks() {
        Blueprint legs = Blueprint.builder().body(BodyDefinition.chain(3)).freeNodes(2).evolvesBody(true).build();
        Blueprint copy = legs.toBuilder().sensors(new Sensors(SensorKind.ALL, 45)).build();

        assertThat(copy.body()).isEqualTo(legs.body());
        assertThat(copy.freeNodes()).isEqualTo(2);
        assertThat(copy.evolvesBody()).isTrue();
        assertThatThrownBy(() -> Blueprint.builder().body(null).build()).isInstanceOf(NullPointerException.class);
    }
}
