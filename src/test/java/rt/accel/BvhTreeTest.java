package rt.accel;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;

class BvhTreeTest {
    static float[] randomBoxes(int n, long seed, boolean sameCentre) {
        SplittableRandom r = new SplittableRandom(seed);
        float[] b = new float[6 * n];
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < 3; k++) {
                double c = sameCentre ? 1 : r.nextDouble(-100, 100), h = r.nextDouble(0, 2);
                BvhTree.putBounds(b, 6 * i + k, c - h, c + h);
            }
        }
        return b;
    }

    /** Every box in exactly one leaf, every node's box containing what is below it. */
    static void checkTree(float[] original, int n, BvhTree t) {
        int[] seen = new int[n];
        if (t.rootCount > 0) {
            checkLeaf(t, t.rootBox, 0, t.rootCount, original, seen);
        } else {
            check(t, 0, t.rootBox, original, seen, 1);
        }
        for (int i = 0; i < n; i++) assertThat(seen[i]).as("box %d", i).isEqualTo(1);
    }

    static void check(BvhTree t, int node, float[] box, float[] boxes, int[] seen, int depth) {
        assertThat(depth).isLessThanOrEqualTo(BvhTree.MAX_DEPTH);
        for (int i = 0; i < 2; i++) {
            float[] child = new float[6];
            for (int k = 0; k < 6; k++) child[k] = t.childBound(node, i, k);
            assertThat(contains(box, 0, child, 0)).isTrue();
            if (t.childCount(node, i) > 0) checkLeaf(t, child, t.childRef(node, i), t.childCount(node, i), boxes, seen);
            else check(t, t.childRef(node, i), child, boxes, seen, depth + 1);
        }
    }

    static void checkLeaf(BvhTree t, float[] box, int first, int count, float[] boxes, int[] seen) {
        for (int k = first; k < first + count; k++) {
            int p = t.primitives[k];
            seen[p]++;
            assertThat(contains(box, 0, boxes, 6 * p)).isTrue();
        }
    }

    static boolean contains(float[] a, int o, float[] b, int p) {
        for (int k = 0; k < 3; k++) if (b[p + k] < a[o + k] || b[p + 3 + k] > a[o + 3 + k]) return false;
        return true;
    }

    @Test
    void smallAndLargeTreesHoldEveryBoxOnce() {
        for (int n : new int[] {1, 2, 5, 100, 3000, BvhTree.PARALLEL_BUILD + 1234}) {
            float[] boxes = randomBoxes(n, n, false);
            checkTree(boxes, n, BvhTree.build(boxes.clone(), n)); // the build reorders its copy
        }
    }

    @Test
    void coincidentCentresStillMakeSmallLeaves() {
        int n = 1000;
        float[] boxes = randomBoxes(n, 5, true);
        BvhTree t = BvhTree.build(boxes.clone(), n);
        checkTree(boxes, n, t);
        for (int i = 0; i < (t.nodeCount() - 1) / 2; i++) {
            assertThat(t.childCount(i, 0)).isLessThanOrEqualTo(4);
            assertThat(t.childCount(i, 1)).isLessThanOrEqualTo(4);
        }
    }

    @Test
    void theBvhFindsWhatALinearSearchFinds() {
        // a mesh big enough for the two-thread build and the sampled splits
        StringBuilder b = new StringBuilder();
        SplittableRandom r = new SplittableRandom(3);
        int n = BvhTree.PARALLEL_BUILD + 5000;
        for (int i = 0; i < n; i++) {
            double x = r.nextDouble(-50, 50), y = r.nextDouble(-50, 50), z = r.nextDouble(-50, 50);
            b.append("vv ").append(x).append(' ').append(y).append(' ').append(z).append(" 0 0 0\n");
            b.append("vv ").append(x + r.nextDouble(0.1, 2)).append(' ').append(y).append(' ').append(z).append(" 0 0 0\n");
            b.append("vv ").append(x).append(' ').append(y + r.nextDouble(0.1, 2)).append(' ').append(z + 0.5).append(" 0 0 0\n");
            b.append("ts ").append(3 * i).append(' ').append(3 * i + 1).append(' ').append(3 * i + 2).append('\n');
        }
        SceneGeometry g = SceneGeometry.of(SceneReader.read(b.toString()).scene());
        Intersector fast = new Intersector(g, Intersector.accelerate(g)), slow = new Intersector(g, null);
        Hit h1 = new Hit(), h2 = new Hit();
        int hits = 0;
        for (int i = 0; i < 300; i++) {
            double ox = r.nextDouble(-60, 60), oy = r.nextDouble(-60, 60), oz = 80;
            double dx = r.nextDouble(-0.3, 0.3), dy = r.nextDouble(-0.3, 0.3), dz = -1;
            boolean a = fast.nearest(ox, oy, oz, dx, dy, dz, 0, Double.POSITIVE_INFINITY, h1);
            boolean c = slow.nearest(ox, oy, oz, dx, dy, dz, 0, Double.POSITIVE_INFINITY, h2);
            assertThat(a).isEqualTo(c);
            if (a) {
                hits++;
                assertThat(h1.t).isEqualTo(h2.t);
                assertThat(h1.index).isEqualTo(h2.index);
            }
            assertThat(fast.occluded(ox, oy, oz, dx, dy, dz, 0, 200)).isEqualTo(slow.occluded(ox, oy, oz, dx, dy, dz, 0, 200));
        }
        assertThat(hits).isGreaterThan(30);
    }
}
