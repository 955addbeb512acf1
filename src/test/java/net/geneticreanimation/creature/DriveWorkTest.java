package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;
import org.junit.jupiter.api.Test;

/** A drive doing known work reports it: a motor at its torque cap spinning a free box up from rest. */
class DriveWorkTest {
    @Test
    void aMotorAtItsCapDoesItsTorqueTimesTheAngleAndGivesItAsKineticEnergy() {
        World world = new World(new Vec2(0, 0));
        Body pivot = world.createBody(new BodyDef());
        BodyDef def = new BodyDef();
        def.type = BodyType.DYNAMIC;
        Body box = world.createBody(def);
        PolygonShape shape = new PolygonShape();
        shape.setAsBox(0.5f, 0.25f);
        box.createFixture(shape, 1f);
        RevoluteJointDef joint = new RevoluteJointDef();
        joint.initialize(pivot, box, new Vec2(0, 0));
        joint.enableMotor = true;
        float torque = 0.2f;
        joint.maxMotorTorque = torque;
        joint.motorSpeed = 1000f;
        MotorWork work = new MotorWork((RevoluteJoint) world.createJoint(joint));
        for (int i = 0; i < 60; i++) {
            world.step(1f / 60, 8, 3);
            work.add();
        }
        double kinetic = 0.5 * box.getInertia() * box.getAngularVelocity() * box.getAngularVelocity();
        // The work is counted with each step's end speed, the turn with the mean: they differ by about one step in 60.
        assertThat(work.joules()).isCloseTo(torque * box.getAngle(), within(torque * box.getAngle() * 0.03));
        assertThat(work.joules()).isCloseTo(kinetic, within(kinetic * 0.03));
        assertThat(work.joules()).isGreaterThan(0);
    }

    @Test
    void aDriveThatDoesNothingReportsNoWork() {
        DrivenJoint idle = (commands, first) -> { };
        assertThat(idle.workJoules()).isZero();
    }
}
