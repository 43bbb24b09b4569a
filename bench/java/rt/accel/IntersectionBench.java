package rt.accel;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jmh.infra.Blackhole;
import rt.parse.SceneReader;

/**
 * The single intersection tests, each over a fixed set of 1024 random rays (so branch
 * prediction sees a realistic mix of hits and misses): ns per ray.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class IntersectionBench {
    static final int RAYS = 1024;
    final double[] rays = new double[6 * RAYS];
    Intersector isect;
    SceneGeometry g;
    Mesh mesh;
    final float[] box = {-1, -1, -1, 1, 1, 1};

    private static final class Mesh {
        final SceneGeometry.Mesh m;
        Mesh(SceneGeometry.Mesh m) { this.m = m; }
    }

    @Setup
    public void setUp() {
        g = SceneGeometry.of(SceneReader.read(
                "vv 0 0 0 1 0 0\nss 0\nvv -1 -1 0 0 0 1\nvv 1 -1 0 0 0 1\nvv 0 1.2 0 0 0 1\nts 1 2 3\n").scene());
        isect = new Intersector(g, Bvh.build(g)); // with trees, so setRay makes the slab reciprocals
        mesh = new Mesh(g.meshes[0]);
        SplittableRandom r = new SplittableRandom(1);
        for (int i = 0; i < RAYS; i++) {
            // from a shell of radius 5 towards a point in the [-1.5, 1.5]³ cube: about half hit
            double ox = r.nextDouble(-1, 1), oy = r.nextDouble(-1, 1), oz = r.nextDouble(-1, 1);
            double len = Math.sqrt(ox * ox + oy * oy + oz * oz);
            rays[6 * i] = 5 * ox / len;
            rays[6 * i + 1] = 5 * oy / len;
            rays[6 * i + 2] = 5 * oz / len;
            rays[6 * i + 3] = r.nextDouble(-1.5, 1.5) - rays[6 * i];
            rays[6 * i + 4] = r.nextDouble(-1.5, 1.5) - rays[6 * i + 1];
            rays[6 * i + 5] = r.nextDouble(-1.5, 1.5) - rays[6 * i + 2];
        }
    }

    private void ray(int i) {
        int o = 6 * i;
        isect.setRay(rays[o], rays[o + 1], rays[o + 2], rays[o + 3], rays[o + 4], rays[o + 5]);
    }

    @Benchmark
    @org.openjdk.jmh.annotations.OperationsPerInvocation(RAYS)
    public void rayBox(Blackhole bh) {
        for (int i = 0; i < RAYS; i++) {
            ray(i);
            bh.consume(isect.boxEntry(box, 0, 0, Double.POSITIVE_INFINITY));
        }
    }

    @Benchmark
    @org.openjdk.jmh.annotations.OperationsPerInvocation(RAYS)
    public void raySphere(Blackhole bh) {
        for (int i = 0; i < RAYS; i++) {
            ray(i);
            bh.consume(isect.sphere(0, 0, Double.POSITIVE_INFINITY));
        }
    }

    @Benchmark
    @org.openjdk.jmh.annotations.OperationsPerInvocation(RAYS)
    public void rayTriangle(Blackhole bh) {
        for (int i = 0; i < RAYS; i++) {
            ray(i);
            bh.consume(isect.triangle(mesh.m, 0, 0, Double.POSITIVE_INFINITY));
        }
    }

    /** The overhead of setting up a ray (reciprocals, the watertight test's shear): subtract it from the above. */
    @Benchmark
    @org.openjdk.jmh.annotations.OperationsPerInvocation(RAYS)
    public void raySetUp() {
        for (int i = 0; i < RAYS; i++) ray(i);
    }

}
