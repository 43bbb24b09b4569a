import java.io.FileInputStream;
import java.lang.management.ManagementFactory;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Path;

/**
 * A/B of two or more builds of rt in one JVM: each jar in its own class loader, warm
 * one-thread renders of the same scene alternated between them, timed as the thread's CPU
 * time. On a shared, loaded machine this is far steadier than whole-process wall times: the
 * load falls on all builds alike within each round, and CPU time leaves out waiting.
 * Usage: java bench/JarAB.java scene.rts SIZE ROUNDS a.jar b.jar ... [-Dprecise=1 before the file]
 * (4 warm-up rounds first; prints min, median and the median's ratio to the first jar's).
 */
public class JarAB {
    public static void main(String[] args) throws Exception {
        String scene = args[0];
        int size = Integer.parseInt(args[1]), rounds = Integer.parseInt(args[2]);
        int n = args.length - 3;
        Object[] renderers = new Object[n], cameras = new Object[n];
        Method[] render = new Method[n];
        for (int j = 0; j < n; j++) {
            ClassLoader cl = new URLClassLoader(new URL[] {Path.of(args[3 + j]).toUri().toURL()}, ClassLoader.getPlatformClassLoader());
            Class<?> reader = cl.loadClass("rt.parse.SceneReader"), opts = cl.loadClass("rt.render.RenderOptions");
            Object read = reader.getMethod("read", java.io.InputStream.class).invoke(null, new FileInputStream(scene));
            Object sc = read.getClass().getMethod("scene").invoke(read);
            Object o = opts.getMethod("defaults").invoke(null);
            o = opts.getMethod("withSize", int.class, int.class).invoke(o, size, size);
            o = opts.getMethod("withThreads", int.class).invoke(o, 1);
            if (System.getProperty("precise") != null) {
                Class<?> mode = cl.loadClass("rt.render.Mode");
                o = opts.getMethod("withMode", mode).invoke(o, mode.getField("PRECISE").get(null));
            }
            Class<?> rc = cl.loadClass("rt.render.Renderer");
            renderers[j] = rc.getConstructor(sc.getClass(), opts).newInstance(sc, o);
            cameras[j] = sc.getClass().getMethod("camera").invoke(sc);
            render[j] = rc.getMethod("render", cameras[j].getClass());
        }
        var mx = ManagementFactory.getThreadMXBean();
        double[][] t = new double[n][rounds];
        for (int i = 0; i < rounds + 4; i++) {
            for (int j = 0; j < n; j++) {
                long a = mx.getCurrentThreadCpuTime();
                render[j].invoke(renderers[j], cameras[j]);
                long b = mx.getCurrentThreadCpuTime();
                if (i >= 4) t[j][i - 4] = (b - a) / 1e6;
            }
        }
        for (int j = 0; j < n; j++) {
            java.util.Arrays.sort(t[j]);
            System.out.printf("%s: min %.0f med %.0f ms (ratio to first: %.3f)%n", args[3 + j], t[j][0], t[j][rounds / 2], t[j][rounds / 2] / t[0][rounds / 2]);
        }
    }
}
