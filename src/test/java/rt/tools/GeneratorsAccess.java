package rt.tools;

import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;

/** The generators' scenes as text, for tests in other packages. */
public final class GeneratorsAccess {
    private GeneratorsAccess() {}

    /** {@code rt.tools.Generate sphere n}: a tessellated sphere of about n triangles, with its stage. */
    public static void sphere(StringBuilder out, long n) {
        try {
            StringWriter w = new StringWriter();
            SceneText s = new SceneText(w);
            Generators.sphereScene(s, n);
            s.flush();
            out.append(w);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
