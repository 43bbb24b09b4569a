package rt.accel;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import rt.parse.SceneReader;

/**
 * Nearest-hit and shadow (any-hit) queries through the BVH against a linear search, over n
 * random spheres or a tessellated sphere of n triangles: ns per ray. The crossover of
 * {@code linear} and {@code bvh} for small n is how {@link Intersector#BVH_THRESHOLD} was chosen.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 4, time = 1)
@Fork(1)
public class TraversalBench {
    static final int RAYS = 1024;

    /** {@code spheres}: n random spheres; {@code mesh}: a tessellated sphere of about n triangles. */
    @Param({"spheres"})
    public String kind;
    @Param({"2", "4", "8", "16", "32"})
    public int n;
    @Param({"bvh", "linear"})
    public String search;

    final double[] rays = new double[6 * RAYS];
    Intersector isect;
    final Hit hit = new Hit();

    @Setup
    public void setUp() {
        ByteArrayOutputStream text = new ByteArrayOutputStream();
        String[] args = kind.equals("spheres") ? new String[] {"spheres", "" + n, "1"} : new String[] {"sphere", "" + n};
        if (!kind.equals("spheres") && !kind.equals("mesh")) throw new IllegalArgumentException("kind: spheres or mesh");
        rt.tools.GenerateAccess.run(args, new PrintStream(text));
        SceneGeometry g = SceneGeometry.of(SceneReader.read(text.toString()).scene());
        isect = new Intersector(g, search.equals("bvh") ? Bvh.build(g) : null); // a tree at every level, whatever the threshold
        // rays from the camera's side through the scene's bounding cube
        double[] b = new double[] {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        float[] f = new float[6];
        for (int i = 0; i < g.boundedCount(); i++) {
            g.bounds(i, f, 0);
            for (int k = 0; k < 3; k++) {
                b[k] = Math.min(b[k], f[k]);
                b[3 + k] = Math.max(b[3 + k], f[3 + k]);
            }
        }
        SplittableRandom r = new SplittableRandom(2);
        for (int i = 0; i < RAYS; i++) {
            double[] o = new double[3], t = new double[3];
            for (int k = 0; k < 3; k++) {
                double c = 0.5 * (b[k] + b[3 + k]), h = 0.5 * (b[3 + k] - b[k]);
                t[k] = c + r.nextDouble(-h, h);
                o[k] = c + (k == 2 ? 3 * h + 1 : r.nextDouble(-h, h));
            }
            for (int k = 0; k < 3; k++) {
                rays[6 * i + k] = o[k];
                rays[6 * i + 3 + k] = t[k] - o[k];
            }
        }
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public int nearest() {
        int hits = 0;
        for (int i = 0; i < RAYS; i++) {
            int o = 6 * i;
            if (isect.nearest(rays[o], rays[o + 1], rays[o + 2], rays[o + 3], rays[o + 4], rays[o + 5], 0, Double.POSITIVE_INFINITY, hit)) hits++;
        }
        return hits;
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public int occluded() {
        int hits = 0;
        for (int i = 0; i < RAYS; i++) {
            int o = 6 * i;
            if (isect.occluded(rays[o], rays[o + 1], rays[o + 2], rays[o + 3], rays[o + 4], rays[o + 5], 1e-3, 1)) hits++;
        }
        return hits;
    }
}
