package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;
import org.junit.jupiter.api.Test;

/** Each kind of input, read off a posed body whose expected values are worked out by hand. */
class SensorsTest {
    private static final PixelScale SCALE = new PixelScale(0.02);

    /** A body posed by hand: centres in original pixels (y down), original angles, contacts. */
    private record Posed(double[] x, double[] y, double[] angle, boolean[] touching) implements SensedBody {
        @Override
        public int parts() {
            return x.length;
        }

        @Override
        public double xPx(int i) {
            return x[i];
        }

        @Override
        public double yPx(int i) {
            return y[i];
        }

        @Override
        public double angle(int i) {
            return angle[i];
        }

        @Override
        public boolean touchesGround(int i) {
            return touching[i];
        }
    }

    /** Five segments 30 px apart; segment i at height y[i] with angle a[i]. */
    private static Posed posed(double[] y, double[] angle) {
        return new Posed(new double[] {-360, -330, -300, -270, -240}, y, angle, new boolean[5]);
    }

    private static double[] read(List<SensorKind> kinds, SensedBody body, int step) {
        Sensors sensors = new Sensors(kinds, 40);
        double[] inputs = new double[sensors.count(BodyDefinition.WORM)];
        sensors.read(body, step, inputs);
        return inputs;
    }

    @Test
    void heightIsEachJointsDifferenceOfCentreHeightsInPixelsAsTheOriginalsWas() {
        Posed body = posed(new double[] {185, 180, 185, 170, 171.5}, new double[5]);
        assertThat(read(List.of(SensorKind.HEIGHT), body, 1)).containsExactly(5, -5, 15, -1.5);
    }

    @Test
    void anglesAreEachJointsBendInRadiansWrappedIntoMinusPiToPi() {
        Posed body = posed(new double[5], new double[] {0, 0.5, 0.5, -1, 3});
        double[] inputs = read(List.of(SensorKind.ANGLES), body, 1);
        assertThat(inputs[0]).isEqualTo(0.5);
        assertThat(inputs[1]).isEqualTo(0.0);
        assertThat(inputs[2]).isEqualTo(-1.5);
        // 3 - (-1) = 4 rad is the same bend as 4 - 2 pi.
        assertThat(inputs[3]).isCloseTo(4 - 2 * Math.PI, within(1e-12));
    }

    @Test
    void headingIsTheRearToFrontAxisAsCosineAndSineWithUpPositive() {
        // Rear centre (-360, 100), front centre (-330, 60): 30 px right, 40 px up.
        Posed body = new Posed(new double[] {-360, -330}, new double[] {100, 60}, new double[2], new boolean[2]);
        Sensors sensors = new Sensors(List.of(SensorKind.HEADING), 40);
        double[] inputs = new double[sensors.count(BodyDefinition.chain(2))];
        sensors.read(body, 1, inputs);
        assertThat(inputs).containsExactly(0.6, 0.8);
    }

    @Test
    void aWormTurnedEndOverEndHeadsLeft() {
        Posed body = new Posed(new double[] {-300, -330}, new double[] {185, 185}, new double[2], new boolean[2]);
        Sensors sensors = new Sensors(List.of(SensorKind.HEADING), 40);
        double[] inputs = new double[2];
        sensors.read(body, 1, inputs);
        assertThat(inputs).containsExactly(-1.0, 0.0);
    }

    @Test
    void sineIsAClockOfTheChosenPeriodInSteps() {
        Posed body = posed(new double[5], new double[5]);
        assertThat(read(List.of(SensorKind.SINE), body, 10)[0]).isEqualTo(1.0);
        assertThat(read(List.of(SensorKind.SINE), body, 20)[0]).isCloseTo(0.0, within(1e-15));
        assertThat(read(List.of(SensorKind.SINE), body, 30)[0]).isEqualTo(-1.0);
        assertThat(read(List.of(SensorKind.SINE), body, 50)[0]).isEqualTo(1.0);
    }

    @Test
    void contactIsOneForEachSegmentTouchingTheGround() {
        Posed body = new Posed(new double[5], new double[5], new double[5],
                new boolean[] {true, false, false, true, true});
        assertThat(read(List.of(SensorKind.CONTACT), body, 1)).containsExactly(1, 0, 0, 1, 1);
    }

    @Test
    void kindsAreFedInTheOrderChosenEachWithItsOwnCount() {
        Posed body = posed(new double[] {185, 180, 185, 170, 171.5}, new double[5]);
        assertThat(read(List.of(SensorKind.SINE, SensorKind.HEIGHT), body, 10)).containsExactly(1, 5, -5, 15, -1.5);
        assertThat(new Sensors(SensorKind.ALL, 40).count(BodyDefinition.WORM)).isEqualTo(4 + 4 + 5 + 2 + 1 + 3 + 2);
        assertThat(new Sensors(SensorKind.ALL, 40).count(BodyDefinition.chain(12))).isEqualTo(11 + 11 + 12 + 2 + 1 + 3 + 2);
    }

    @Test
    void groundAheadIsTheGroundsDepthBelowTheTrackedPartAtThreePointsAheadInTenthsOfAPixel() {
        Posed front = posed(new double[] {185, 185, 185, 185, 180}, new double[5]);
        assertThat(read(List.of(SensorKind.GROUND_AHEAD), front, 1)).containsExactly(1, 1, 1);
        Terrain steps = Terrain.of("steps", 1, List.of(), List.of(new Terrain.Feature(TerrainFeature.STEPS_UP,
                List.of(20.0, 40.0, 3.0, -200.0))));
        SensedBody onSteps = new SensedBody() {
            @Override
            public int parts() {
                return 5;
            }

            @Override
            public double xPx(int i) {
                return front.xPx(i);
            }

            @Override
            public double yPx(int i) {
                return front.yPx(i);
            }

            @Override
            public double angle(int i) {
                return 0;
            }

            @Override
            public boolean touchesGround(int i) {
                return false;
            }

            @Override
            public double groundYPx(double xPx) {
                return steps.groundYPx(xPx);
            }
        };
        // The front at x = -240, y = 180: 30 px ahead the level start (190), 60 px ahead the first step's top
        // (170), 120 px ahead the face of the third (its top, 130).
        assertThat(read(List.of(SensorKind.GROUND_AHEAD), onSteps, 1)).containsExactly(1, -1, -5);
    }

    /** A jbox2d world with the original's ground (top at y = 0 m) and gravity, and a worm in it. */
    private static final class GroundWorld {
        final World world = new World(new Vec2(0, -SCALE.acceleration(10)));
        final Animal worm;

        GroundWorld() {
            world.setAllowSleep(false);
            BodyDef def = new BodyDef();
            def.position.set(0, -1);
            Body ground = world.createBody(def);
            PolygonShape box = new PolygonShape();
            box.setAsBox(100, 1);
            FixtureDef fixture = new FixtureDef();
            fixture.shape = box;
            fixture.friction = 0.2f;
            ground.createFixture(fixture);
            worm = new Animal(world, Blueprint.ORIGINAL, SCALE, new Servo(5, 785), new Surface(0.2f, 0f, org.jbox2d.common.Settings.polygonRadius),
                    Setae.NONE);
        }

        void step(int steps) {
            for (int i = 0; i < steps; i++) {
                world.step(1f / 60, 20, 10);
            }
        }
    }

    @Test
    void aWormLyingOnTheGroundTouchesItWithEverySegment() {
        GroundWorld ground = new GroundWorld();
        boolean[] before = new boolean[5];
        for (int i = 0; i < 5; i++) {
            before[i] = ground.worm.touchesGround(i);
        }
        ground.step(240);

        assertThat(before).containsOnly(false);
        double[] inputs = new double[5];
        new Sensors(List.of(SensorKind.CONTACT), 40).read(ground.worm, 240, inputs);
        assertThat(inputs).containsExactly(1, 1, 1, 1, 1);
        assertThat(ground.worm.pose().touching()).containsOnly(true);
    }

    @Test
    void aWormTiltedUpFromItsRearSegmentTouchesWithThatSegmentOnly() {
        GroundWorld ground = new GroundWorld();
        // Tilt the straight worm rigidly by 0.3 rad, front up (counter-clockwise on screen, a
        // negative angle in the original's sense), so that only segment 0's rear bottom corner
        // reaches 0.3 px into the ground: segment 1's lowest corner is then 190.3 - 30 sin 0.3
        // = 181.4 px, about 8.6 px above the ground's top at 190 px.
        double tilt = 0.3;
        double y0 = 190.3 - 10 * Math.sin(tilt) - 5 * Math.cos(tilt);
        for (int i = 0; i < 5; i++) {
            ground.worm.place(i, -360 + 30 * i * Math.cos(tilt), y0 - 30 * i * Math.sin(tilt), -tilt);
        }
        ground.step(2);

        double[] inputs = new double[5];
        new Sensors(List.of(SensorKind.CONTACT), 40).read(ground.worm, 2, inputs);
        assertThat(inputs).containsExactly(1, 0, 0, 0, 0);
    }
}
