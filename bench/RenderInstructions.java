import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.file.Files;
import java.nio.file.Path;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;

/**
 * The target of bench/render-instructions.sh: renders a scene WARM times on one thread, says
 * "ready" and waits for a line on standard input (callgrind's instrumentation is switched on
 * meanwhile), renders it N times, says "done" and waits for a line again (instrumentation
 * off), so that the count is that of the N renders alone, without start-up and compilation.
 * Usage: java -cp rt.jar:bench-out RenderInstructions scene.rts SIZE WARM N
 *
 * <p>With {@code -Drt.c1=true} the per-ray code is first kept to C1 as {@code rt} itself
 * keeps it for renders of up to 4·10⁶ rays ({@code rt.cli.CompilerChoice}, reached by
 * reflection: it is package-private), so that the count is that of the code such renders run;
 * without it the warm-up leaves that code to C2, as in a long render.
 */
public class RenderInstructions {
    public static void main(String[] args) throws Exception {
        if (Boolean.getBoolean("rt.c1")) keepRayCodeToC1();
        ReadResult read = SceneReader.read(Files.readString(Path.of(args[0])));
        int size = Integer.parseInt(args[1]), warm = Integer.parseInt(args[2]), n = Integer.parseInt(args[3]);
        Renderer r = new Renderer(read.scene(), new RenderOptions(size, size, 1, Mode.REFERENCE, 1));
        BufferedReader in = new BufferedReader(new InputStreamReader(System.in));
        long sum = 0; // keeps the renders' results alive
        for (int i = 0; i < warm; i++) sum += r.render(read.scene().camera()).rgb()[0];
        System.out.println("ready");
        System.out.flush();
        in.readLine();
        for (int i = 0; i < n; i++) sum += r.render(read.scene().camera()).rgb()[0];
        System.out.println("done " + sum);
        System.out.flush();
        in.readLine();
    }

    private static void keepRayCodeToC1() throws ReflectiveOperationException {
        Class<?> choice = Class.forName("rt.cli.CompilerChoice");
        java.lang.reflect.Field patterns = choice.getDeclaredField("RAY_CODE");
        java.lang.reflect.Method keep = choice.getDeclaredMethod("keepToC1", String.class);
        patterns.setAccessible(true);
        keep.setAccessible(true);
        if (!(Boolean) keep.invoke(null, patterns.get(null))) throw new IllegalStateException("the JVM refused the C1 directive");
    }
}
