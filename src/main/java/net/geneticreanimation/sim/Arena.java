package net.geneticreanimation.sim;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.creature.Terrain;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;

/**
 * The arena a creature lives its life in, the original's world in a fresh jbox2d world (named
 * apart from jbox2d's {@code World}, which it holds): gravity, a static box ground whose top is the
 * original's y = 190 px, and a static box wall at the left so the animal cannot escape
 * backwards; or, with a terrain, the terrain's ground ({@link Terrain#build}), and in water no
 * gravity and the water's drag on every part before each step. Stepped at a fixed time step only.
 *
 * <p>Choices that keep results reproducible: a fresh jbox2d world per evaluation (a reused one
 * remembers what ran in it), sleeping off (a sleeping body's velocities are zeroed on a timer
 * that motor commands do not reset), and box shapes only (edge shapes share static scratch
 * objects between worlds, which breaks parallel runs). Not thread-safe: one thread steps it.
 */
public final class Arena {
    /** The original's ground: 8000 x 100 px centred at (400, 240). Its left end is kept. */
    public static final double GROUND_LEFT_PX = Terrain.LEFT_PX;
    /**
     * The ground is longer than the original's 8000 px so that good animals, which travel
     * thousands of pixels, never run off its end (see docs/model.md).
     */
    public static final double GROUND_LENGTH_PX = 80_000;
    public static final double GROUND_HEIGHT_PX = 100;
    /** The original's wall: 20 x 300 px centred at (-400, 40). */
    public static final double WALL_X_PX = -400;
    public static final double WALL_Y_PX = 40;
    public static final double WALL_WIDTH_PX = 20;
    public static final double WALL_HEIGHT_PX = 300;

    private final org.jbox2d.dynamics.World world;
    private final BalancedWorldPool pool = new BalancedWorldPool();
    private final PhysicsSettings settings;
    private final float timeStep;
    private Animal animal;

    public Arena(PhysicsSettings settings) {
        this.settings = settings;
        this.timeStep = (float) settings.timeStep();
        PixelScale scale = settings.scale();
        // A pool that jbox2d's leaking rope joint cannot run dry (BalancedWorldPool).
        Habitat habitat = settings.habitat();
        world = new org.jbox2d.dynamics.World(new Vec2(0f,
                -scale.acceleration(habitat.medium().gravity(settings.gravity()))), pool);
        world.setAllowSleep(false);
        world.setContinuousPhysics(settings.continuousCollision());
        if (habitat.terrain().isFlat()) {
            addStaticBox(scale, GROUND_LEFT_PX + GROUND_LENGTH_PX / 2,
                    PixelScale.GROUND_TOP_PX + GROUND_HEIGHT_PX / 2, GROUND_LENGTH_PX, GROUND_HEIGHT_PX);
        } else {
            habitat.terrain().build(world, scale, settings.surface());
        }
        addStaticBox(scale, WALL_X_PX, WALL_Y_PX, WALL_WIDTH_PX, WALL_HEIGHT_PX);
    }

    private void addStaticBox(PixelScale scale, double centreXPx, double centreYPx, double widthPx, double heightPx) {
        BodyDef def = new BodyDef();
        def.position.set(scale.x(centreXPx), scale.y(centreYPx));
        Body body = world.createBody(def);
        PolygonShape box = new PolygonShape();
        box.setAsBox(scale.length(widthPx / 2), scale.length(heightPx / 2));
        body.createFixture(settings.surface().fixture(box));
    }

    /** The jbox2d world, for building creatures into it. */
    public org.jbox2d.dynamics.World world() {
        return world;
    }

    /**
     * Builds the arena's animal, of {@code blueprint}, joined, scaled and rubbed as the settings
     * say. An arena holds one creature: a second would share its life.
     */
    public Animal addAnimal(Blueprint blueprint) {
        if (animal != null) {
            throw new IllegalStateException("the arena already holds an animal");
        }
        requireSameJoint(blueprint, settings);
        Habitat habitat = settings.habitat();
        animal = new Animal(world, blueprint, settings.scale(), settings.drive(), settings::drive, settings.surface(),
                settings.bristles(), habitat.terrain(), habitat.medium(), habitat.drag());
        return animal;
    }

    /**
     * Refuses a blueprint whose run joint is not the settings': the blueprint's joint gives the
     * brain its outputs and the drawing, the settings' builds the drives, and the two must be one.
     */
    public static void requireSameJoint(Blueprint blueprint, PhysicsSettings settings) {
        if (blueprint.joint() != settings.joint()) {
            throw new IllegalArgumentException("the blueprint's joint is " + blueprint.joint().key()
                    + " but the physics' joint is " + settings.joint().key() + ": they must be the same");
        }
    }

    /** The settings this arena was built with. */
    public PhysicsSettings settings() {
        return settings;
    }

    /** The animal built into this arena, or null: for benchmarks that drive it open-loop. */
    public Animal animal() {
        return animal;
    }

    /** Advances one fixed step. */
    public void step() {
        if (animal != null) {
            animal.meetMedium();
        }
        world.step(timeStep, settings.velocityIterations(), settings.positionIterations());
        pool.balance();
    }
}
