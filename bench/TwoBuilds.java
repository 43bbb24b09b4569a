import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * Render time of two builds of rt, loaded side by side in one JVM (a class loader each) and
 * alternated A B, B A, A B, ... after three warm-up renders each: a load-independent
 * comparison on a shared, noisy machine, as the median of the per-pair ratios B/A with its
 * quartiles. Run it A/A first to see the noise floor. With one thread the render runs on the
 * calling thread, and its CPU time is measured (another process's load does not count);
 * with more, wall time. JVM flags apply to both builds (-XX:TieredStopAtLevel=1 compares
 * the C1 code that short whole-process renders run).
 *
 * <pre>
 * javac -d bench-out bench/TwoBuilds.java
 * java -cp bench-out TwoBuilds A.jar B.jar ROUNDS THREADS scene.rts[@WxH[@SPP]]...
 * </pre>
 */
public class TwoBuilds {
    private record Build(Object renderer, Method renderMethod, Object camera) {
        void render() throws Exception { renderMethod.invoke(renderer, camera); }
    }

    private static Build load(String jar, String scene, int w, int h, int spp, int threads) throws Exception {
        ClassLoader cl = new URLClassLoader(new URL[] {Path.of(jar).toUri().toURL()}, ClassLoader.getPlatformClassLoader());
        Object read = cl.loadClass("rt.parse.SceneReader").getMethod("read", String.class).invoke(null, scene);
        Object s = read.getClass().getMethod("scene").invoke(read);
        Class<?> modeClass = cl.loadClass("rt.render.Mode"), optionsClass = cl.loadClass("rt.render.RenderOptions");
        Class<?> sceneClass = cl.loadClass("rt.scene.Scene");
        Object options = optionsClass.getConstructor(int.class, int.class, int.class, modeClass, int.class)
                .newInstance(w, h, spp, modeClass.getField("REFERENCE").get(null), threads);
        Object renderer = cl.loadClass("rt.render.Renderer").getConstructor(sceneClass, optionsClass).newInstance(s, options);
        renderer.getClass().getMethod("prepare").invoke(renderer);
        Method render = renderer.getClass().getMethod("render", cl.loadClass("rt.scene.Camera"));
        return new Build(renderer, render, sceneClass.getMethod("camera").invoke(s));
    }

    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    /** Nanoseconds: this thread's CPU time for a one-thread render (it runs on this thread), else wall time. */
    private static long now(int threads) { return threads == 1 ? THREADS.getCurrentThreadCpuTime() : System.nanoTime(); }

    public static void main(String[] args) throws Exception {
        int rounds = Integer.parseInt(args[2]), threads = Integer.parseInt(args[3]);
        for (int k = 4; k < args.length; k++) {
            String[] spec = args[k].split("@");
            int w = 512, h = 512, spp = 1;
            if (spec.length > 1) {
                String[] size = spec[1].split("x");
                w = Integer.parseInt(size[0]);
                h = Integer.parseInt(size[1]);
            }
            if (spec.length > 2) spp = Integer.parseInt(spec[2]);
            String scene = Files.readString(Path.of(spec[0]));
            Build a = load(args[0], scene, w, h, spp, threads), b = load(args[1], scene, w, h, spp, threads);
            for (int i = 0; i < 3; i++) {
                a.render();
                b.render();
            }
            double[] ta = new double[rounds], tb = new double[rounds], ratio = new double[rounds];
            for (int i = 0; i < rounds; i++) {
                for (int j = 0; j < 2; j++) {
                    boolean isA = (j == 0) == (i % 2 == 0);
                    long t0 = now(threads);
                    (isA ? a : b).render();
                    double ms = (now(threads) - t0) / 1e6;
                    if (isA) ta[i] = ms;
                    else tb[i] = ms;
                }
                ratio[i] = tb[i] / ta[i];
            }
            Arrays.sort(ta);
            Arrays.sort(tb);
            Arrays.sort(ratio);
            System.out.printf("%-24s %dx%d spp %d: A %.1f ms, B %.1f ms (" + (threads == 1 ? "thread CPU" : "wall") + ") (medians of %d); B/A %.3f (quartiles %.3f-%.3f)%n",
                    Path.of(spec[0]).getFileName(), w, h, spp, ta[rounds / 2], tb[rounds / 2], rounds,
                    ratio[rounds / 2], ratio[rounds / 4], ratio[3 * rounds / 4]);
        }
    }
}
