import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.List;
import rt.accel.Intersector;
import rt.accel.SceneGeometry;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;

/**
 * Reading and the scene set-up (the meshes' BVHs included) of one scene, ROUNDS times in one
 * JVM: wall and process CPU (all threads: parsers, builders, JIT, GC) per phase and round.
 * The first round is the cold one a user gets; the later ones show the work itself, warm.
 * CPU ÷ wall above 1 is the phase using both cores. Compiles against any rt.jar (it uses
 * only the public reader and geometry), so two builds can be compared in turn.
 * Usage: javac -cp target/rt.jar -d bench-out bench/LoadPhases.java &&
 *        java -cp target/rt.jar:bench-out LoadPhases bench-out/sphere-1e6.rts ROUNDS
 */
public class LoadPhases {
    static long cpu() {
        return ((com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }

    public static void main(String[] args) throws Exception {
        int rounds = Integer.parseInt(args[1]);
        for (int r = 0; r < rounds; r++) {
            long t0 = System.nanoTime(), c0 = cpu();
            ReadResult read;
            try (SourceInput in = SourceInput.open(List.of(Path.of(args[0])))) {
                read = SceneReader.read(in);
            }
            long t1 = System.nanoTime(), c1 = cpu();
            SceneGeometry g = SceneGeometry.of(read.scene());
            Intersector.accelerate(g);
            long t2 = System.nanoTime(), c2 = cpu();
            System.out.printf("round %d: read %.0f ms (CPU %.0f ms), set-up and BVH %.0f ms (CPU %.0f ms)%n", r + 1,
                    (t1 - t0) / 1e6, (c1 - c0) / 1e6, (t2 - t1) / 1e6, (c2 - c1) / 1e6);
        }
    }
}
