package rt.accel;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;
import rt.scene.Scene;
import rt.scene.Triangles;

/**
 * The parallel build makes exactly the tree the build before it made ({@link ReferenceBvhBuild},
 * main at 3005bc7): the same interior nodes in the same order, bit for bit, the same leaf
 * order and root. So every traversal visits the same boxes and meets equal-t hits in the
 * same order, and no pixel can change.
 */
class BvhSameTreeTest {
    static void assertSameTree(float[] boxes, int n) {
        ReferenceBvhBuild old = ReferenceBvhBuild.build(boxes.clone(), n);
        BvhTree now = BvhTree.build(boxes.clone(), n);
        assertThat(now.nodeCount).as("node count, n = %d", n).isEqualTo(old.nodeCount);
        assertThat(now.rootCount).as("root leaf").isEqualTo(old.rootCount);
        assertThat(now.rootBox).isEqualTo(old.rootBox);
        assertThat(Arrays.mismatch(now.primitives, old.primitives)).as("first difference in the leaf order, n = %d", n).isEqualTo(-1);
        int interior = (now.nodeCount - 1) / 2;
        if (now.nodeCount == 0 || now.rootCount > 0) interior = 0;
        assertThat(now.nodes.length).isGreaterThanOrEqualTo(BvhTree.NODE * interior);
        assertThat(Arrays.mismatch(Arrays.copyOf(old.nodes, BvhTree.NODE * interior), Arrays.copyOf(now.nodes, BvhTree.NODE * interior)))
                .as("first difference in the node array, n = %d", n).isEqualTo(-1);
    }

    @Test
    void randomBoxesOfEverySizeGiveTheSameTree() {
        for (int n : new int[] {0, 1, 2, 4, 5, 6, 9, 17, 100, 1000, 4097, 9000, 33000, BvhTree.PARALLEL_BUILD - 1,
                BvhTree.PARALLEL_BUILD, 70_000, 200_000}) {
            assertSameTree(BvhTreeTest.randomBoxes(n, 31 + n, false), n);
        }
    }

    @Test
    void clusteredCoincidentAndFlatBoxesGiveTheSameTree() {
        SplittableRandom r = new SplittableRandom(7);
        int n = 120_000;
        float[] b = new float[6 * n];
        for (int i = 0; i < n; i++) {
            // a few tight clusters, many boxes with one centre, and flat ones (zero extent on an axis)
            int kind = r.nextInt(4);
            for (int k = 0; k < 3; k++) {
                double c = kind == 0 ? 5 : kind == 1 ? r.nextInt(3) * 1e-3 : r.nextDouble(-1, 1) * (k == 1 ? 0 : 1e4);
                double h = kind == 3 ? 0 : r.nextDouble(0, 1e-2);
                BvhTree.putBounds(b, 6 * i + k, c - h, c + h);
            }
        }
        assertSameTree(b, n);
        assertSameTree(BvhTreeTest.randomBoxes(60_000, 3, true), 60_000); // all centroids coincide
    }

    @Test
    void realAndGeneratedMeshesGiveTheSameTree() throws IOException {
        for (String model : new String[] {"stanford-bunny.obj", "spot.obj", "teapot.obj"}) {
            Path p = Path.of("../shared/models", model);
            if (!Files.exists(p)) continue;
            float[] b = objBoxes(Files.readAllLines(p));
            assertSameTree(b, b.length / 6);
        }
        StringBuilder text = new StringBuilder();
        rt.tools.GeneratorsAccess.sphere(text, 300_000);
        Scene s = SceneReader.read(text.toString()).scene();
        Triangles t = s.root().triangles().get(0);
        assertSameTree(Mesh.bounds(s.vertices(), t), t.count());
    }

    /** Triangle boxes of an OBJ's faces (fans), as a mesh of it would have them. */
    static float[] objBoxes(java.util.List<String> lines) {
        double[] v = new double[3 * lines.size()];
        int nv = 0;
        float[] b = new float[6 * 2 * lines.size()];
        int nt = 0;
        for (String line : lines) {
            String[] f = line.trim().split("\\s+");
            if (f[0].equals("v")) {
                for (int k = 0; k < 3; k++) v[3 * nv + k] = Double.parseDouble(f[1 + k]);
                nv++;
            } else if (f[0].equals("f")) {
                int a = Integer.parseInt(f[1].split("/")[0]) - 1;
                for (int c = 2; c + 1 < f.length; c++) {
                    int i = Integer.parseInt(f[c].split("/")[0]) - 1, j = Integer.parseInt(f[c + 1].split("/")[0]) - 1;
                    for (int k = 0; k < 3; k++) {
                        double x = v[3 * a + k], y = v[3 * i + k], z = v[3 * j + k];
                        BvhTree.putBounds(b, 6 * nt + k, Math.min(x, Math.min(y, z)), Math.max(x, Math.max(y, z)));
                    }
                    nt++;
                }
            }
        }
        return Arrays.copyOf(b, 6 * nt);
    }

    @Test
    void boundsRoundOutwardsAsMathNextDownAndNextUpDo() {
        SplittableRandom r = new SplittableRandom(11);
        float[] out = new float[6];
        double[] special = {0, -0.0, 1e-46, -1e-46, 1e-40, -1e-40, 1, -1, 3.4e38, -3.4e38, 1e39, -1e39,
            Double.MIN_VALUE, -Double.MIN_VALUE, Float.MIN_VALUE, -Float.MIN_VALUE};
        for (int i = 0; i < 200_000; i++) {
            double lo = i < special.length ? special[i] : r.nextDouble(-1, 1) * Math.pow(10, r.nextInt(-50, 50));
            double hi = i < special.length ? special[i] : lo + Math.abs(r.nextDouble()) * Math.pow(10, r.nextInt(-50, 50));
            BvhTree.putBounds(out, 0, lo, hi);
            float l = (float) lo, h = (float) hi;
            assertThat(Float.floatToRawIntBits(out[0])).isEqualTo(Float.floatToRawIntBits(l > lo ? Math.nextDown(l) : l));
            assertThat(Float.floatToRawIntBits(out[3])).isEqualTo(Float.floatToRawIntBits(h < hi ? Math.nextUp(h) : h));
        }
    }

    /** The SAH cost as a recursion over the tree (the flat loop of {@link BvhTree#sahCost} must agree). */
    static double cost(BvhTree t, int node, double rootArea) {
        double sum = 0;
        for (int i = 0; i < 2; i++) {
            float[] box = new float[6];
            for (int k = 0; k < 6; k++) box[k] = t.childBound(node, i, k);
            double a = BvhTree.area(box, 0) / rootArea;
            sum += t.childCount(node, i) > 0 ? a * t.childCount(node, i) : a + cost(t, t.childRef(node, i), rootArea);
        }
        return sum;
    }

    @Test
    void theSahCostIsTheHeuristicsSumOverTheTree() {
        float[] b = BvhTreeTest.randomBoxes(20_000, 9, false);
        BvhTree t = BvhTree.build(b.clone(), 20_000);
        double expected = 1 + cost(t, 0, BvhTree.area(t.rootBox, 0));
        assertThat(t.sahCost()).isCloseTo(expected, org.assertj.core.data.Offset.offset(1e-9 * expected));
        assertThat(t.sahCost()).isBetween(2.0, 20_000.0);
        assertThat(BvhTree.build(BvhTreeTest.randomBoxes(3, 1, false), 3).sahCost()).isEqualTo(3); // one leaf
    }
}
