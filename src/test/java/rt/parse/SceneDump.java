package rt.parse;

import java.util.IdentityHashMap;
import java.util.Map;
import rt.scene.Group;
import rt.scene.Instance;
import rt.scene.Scene;
import rt.scene.Surface;
import rt.scene.Triangles;

/**
 * A scene model written out whole as text — every vertex, surface, triangle, material,
 * transform, instance, light, the camera and the settings, numbers in Java's shortest exact
 * form — so that two readers' scenes can be compared field by field with one string compare.
 */
public final class SceneDump {
    private SceneDump() {}

    public static String of(ReadResult r) {
        StringBuilder b = new StringBuilder();
        b.append("lines ").append(r.lines()).append('\n');
        for (Diagnostic d : r.diagnostics()) b.append(d.format(r.sources())).append('\n');
        Scene s = r.scene();
        b.append("vertices ").append(s.vertices().count()).append('\n');
        for (int i = 0; i < s.vertices().count(); i++) {
            for (int k = 0; k < 6; k++) b.append(s.vertices().component(i, k)).append(k == 5 ? '\n' : ' ');
        }
        b.append("materials ").append(s.materials()).append('\n');
        group(b, s.root(), new IdentityHashMap<>(), "root");
        b.append("lights ").append(s.lights()).append('\n');
        b.append("camera ").append(s.camera()).append('\n');
        b.append("settings ").append(s.settings()).append('\n');
        return b.toString();
    }

    private static void group(StringBuilder b, Group g, Map<Group, String> seen, String name) {
        String known = seen.get(g);
        if (known != null) {
            b.append("group ").append(name).append(" = ").append(known).append('\n');
            return;
        }
        seen.put(g, name);
        b.append("group ").append(name).append('\n');
        for (Surface s : g.surfaces()) b.append("  ").append(s).append('\n');
        for (Triangles t : g.triangles()) {
            b.append("  triangles ").append(t.count()).append(' ').append(t.transform()).append('\n');
            for (int i = 0; i < t.count(); i++) {
                b.append("   ").append(t.corner(i, 0)).append(' ').append(t.corner(i, 1)).append(' ').append(t.corner(i, 2))
                        .append(" m").append(t.material(i)).append(" @").append(t.line(i)).append('\n');
            }
        }
        int k = 0;
        for (Instance i : g.instances()) {
            b.append("  instance ").append(i.name()).append(' ').append(i.transform()).append(" @").append(i.line()).append('\n');
            group(b, i.model(), seen, name + "/" + k++);
        }
    }
}
