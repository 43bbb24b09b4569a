import java.io.FileInputStream;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.RenderOptions;
import rt.render.Renderer;

/**
 * Render time with 1 and with 2 threads in one JVM, alternating, after the JIT has compiled
 * the hot loops (the first rounds are warm-up): the scaling of the renderer itself, without
 * the compiler threads that compete with the render threads in a short whole-process run.
 * Usage: java -cp target/rt.jar:bench-out ThreadScaling scene.rts SIZE ROUNDS
 */
public class ThreadScaling {
    /** Rounds before measuring: the JIT is still compiling and recompiling the mesh paths in the first few. */
    static final int WARM_UP = 6;

    public static void main(String[] args) throws Exception {
        ReadResult read = SceneReader.read(new FileInputStream(args[0]));
        int size = Integer.parseInt(args[1]), rounds = Integer.parseInt(args[2]);
        Renderer one = new Renderer(read.scene(), RenderOptions.defaults().withSize(size, size).withThreads(1));
        Renderer two = new Renderer(read.scene(), RenderOptions.defaults().withSize(size, size).withThreads(2));
        double[] t1 = new double[rounds], t2 = new double[rounds];
        for (int i = 0; i < rounds + WARM_UP; i++) {
            long a = System.nanoTime();
            one.render(read.scene().camera());
            long b = System.nanoTime();
            two.render(read.scene().camera());
            long c = System.nanoTime();
            if (i >= WARM_UP) {
                t1[i - WARM_UP] = (b - a) / 1e6;
                t2[i - WARM_UP] = (c - b) / 1e6;
            }
        }
        java.util.Arrays.sort(t1);
        java.util.Arrays.sort(t2);
        double m1 = t1[rounds / 2], m2 = t2[rounds / 2];
        System.out.printf("in one JVM, after %d warm-up rounds, median of %d: 1 thread %.0f ms, 2 threads %.0f ms, speed-up %.2fx%n",
                WARM_UP, rounds, m1, m2, m1 / m2);
    }
}
