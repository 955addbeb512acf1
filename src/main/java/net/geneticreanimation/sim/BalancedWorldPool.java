package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.jbox2d.collision.AABB;
import org.jbox2d.collision.Collision;
import org.jbox2d.collision.Distance;
import org.jbox2d.collision.TimeOfImpact;
import org.jbox2d.common.Mat22;
import org.jbox2d.common.Mat33;
import org.jbox2d.common.Rot;
import org.jbox2d.common.Vec2;
import org.jbox2d.common.Vec3;
import org.jbox2d.dynamics.contacts.Contact;
import org.jbox2d.pooling.IDynamicStack;
import org.jbox2d.pooling.IWorldPool;
import org.jbox2d.pooling.normal.DefaultWorldPool;

/**
 * A jbox2d world's pool of scratch objects that a leak cannot exhaust. jbox2d 2.2.1.1's rope
 * joint returns early from {@code initVelocityConstraints} when its two ends are closer than its
 * linear slop, without giving back the two rotations and the vector it took; jbox2d's own pool
 * holds 100 of each, so a world whose ropes go slack that way 50 times throws an
 * {@link ArrayIndexOutOfBoundsException} in the middle of a life (a snake of 12 segments with
 * the strongest muscles did). Here rotations and vectors come from stacks that grow as needed
 * and are emptied after every step ({@link #balance}), when jbox2d holds none of them; the rest
 * is jbox2d's own pool.
 *
 * <p>The objects are scratch: jbox2d sets each before it reads it, so which object it gets
 * changes no result. Nothing is allocated once the stacks have grown to a step's need. Not
 * thread-safe: one world, one thread.
 */
final class BalancedWorldPool implements IWorldPool {
    private final DefaultWorldPool pool = new DefaultWorldPool(100, 10);
    private final Stack<Vec2> vectors = new Stack<>(Vec2::new, Vec2[]::new);
    private final Stack<Rot> rotations = new Stack<>(Rot::new, Rot[]::new);

    /** Gives back whatever a step did not: called between steps, when jbox2d holds no scratch object. */
    void balance() {
        vectors.clear();
        rotations.clear();
    }

    @Override
    public Vec2 popVec2() {
        return vectors.pop();
    }

    @Override
    public Vec2[] popVec2(int count) {
        return vectors.pop(count);
    }

    @Override
    public void pushVec2(int count) {
        vectors.push(count);
    }

    @Override
    public Rot popRot() {
        return rotations.pop();
    }

    @Override
    public void pushRot(int count) {
        rotations.push(count);
    }

    @Override
    public IDynamicStack<Contact> getPolyContactStack() {
        return pool.getPolyContactStack();
    }

    @Override
    public IDynamicStack<Contact> getCircleContactStack() {
        return pool.getCircleContactStack();
    }

    @Override
    public IDynamicStack<Contact> getPolyCircleContactStack() {
        return pool.getPolyCircleContactStack();
    }

    @Override
    public IDynamicStack<Contact> getEdgeCircleContactStack() {
        return pool.getEdgeCircleContactStack();
    }

    @Override
    public IDynamicStack<Contact> getEdgePolyContactStack() {
        return pool.getEdgePolyContactStack();
    }

    @Override
    public IDynamicStack<Contact> getChainCircleContactStack() {
        return pool.getChainCircleContactStack();
    }

    @Override
    public IDynamicStack<Contact> getChainPolyContactStack() {
        return pool.getChainPolyContactStack();
    }

    @Override
    public Vec3 popVec3() {
        return pool.popVec3();
    }

    @Override
    public Vec3[] popVec3(int count) {
        return pool.popVec3(count);
    }

    @Override
    public void pushVec3(int count) {
        pool.pushVec3(count);
    }

    @Override
    public Mat22 popMat22() {
        return pool.popMat22();
    }

    @Override
    public Mat22[] popMat22(int count) {
        return pool.popMat22(count);
    }

    @Override
    public void pushMat22(int count) {
        pool.pushMat22(count);
    }

    @Override
    public Mat33 popMat33() {
        return pool.popMat33();
    }

    @Override
    public void pushMat33(int count) {
        pool.pushMat33(count);
    }

    @Override
    public AABB popAABB() {
        return pool.popAABB();
    }

    @Override
    public AABB[] popAABB(int count) {
        return pool.popAABB(count);
    }

    @Override
    public void pushAABB(int count) {
        pool.pushAABB(count);
    }

    @Override
    public Collision getCollision() {
        return pool.getCollision();
    }

    @Override
    public TimeOfImpact getTimeOfImpact() {
        return pool.getTimeOfImpact();
    }

    @Override
    public Distance getDistance() {
        return pool.getDistance();
    }

    @Override
    public float[] getFloatArray(int length) {
        return pool.getFloatArray(length);
    }

    @Override
    public int[] getIntArray(int length) {
        return pool.getIntArray(length);
    }

    @Override
    public Vec2[] getVec2Array(int length) {
        return pool.getVec2Array(length);
    }

    /** A stack of scratch objects that grows when it runs out, as jbox2d's ordered stack does not. */
    private static final class Stack<T> {
        private final Supplier<T> factory;
        private final java.util.function.IntFunction<T[]> arrays;
        private final List<T> objects = new ArrayList<>();
        /** The arrays {@link #pop(int)} hands out, by length: jbox2d copies out of them at once. */
        private final List<T[]> containers = new ArrayList<>();
        private int size;

        Stack(Supplier<T> factory, java.util.function.IntFunction<T[]> arrays) {
            this.factory = factory;
            this.arrays = arrays;
        }

        T pop() {
            if (size == objects.size()) {
                objects.add(factory.get());
            }
            return objects.get(size++);
        }

        T[] pop(int count) {
            while (containers.size() <= count) {
                containers.add(arrays.apply(containers.size()));
            }
            T[] container = containers.get(count);
            for (int k = 0; k < count; k++) {
                container[k] = pop();
            }
            return container;
        }

        void push(int count) {
            size -= count;
            if (size < 0) {
                throw new IllegalStateException("jbox2d gave back more scratch objects than it took");
            }
        }

        void clear() {
            size = 0;
        }
    }
}
