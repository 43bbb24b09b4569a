package rt.cli;

import java.lang.reflect.Field;
import java.lang.reflect.Method;

/**
 * The JVM's diagnostic commands (what {@code jcmd PID COMMAND} sends), run from inside the
 * process, for {@link CompilerChoice}. HotSpot executes them in
 * {@code com.sun.management.internal.DiagnosticCommandImpl.executeDiagnosticCommand}, a
 * private native method of a package that {@code jdk.management} does not open; two ways in:
 *
 * <ul>
 *   <li><b>opened</b> ({@code --add-opens jdk.management/com.sun.management.internal}, e.g.
 *       from a launcher): the JDK's own factory makes the instance;
 *   <li><b>not opened</b> (a plain {@code java -jar rt.jar} on JDK 17–22): the method is made
 *       accessible through {@code sun.misc.Unsafe}, which {@code jdk.unsupported} exports to
 *       every module; the command's native library is loaded as the JDK loads it, and the
 *       instance is allocated without its constructor (the native method reads no field).
 * </ul>
 *
 * <p>Why not the manifest's {@code Add-Opens}, which the first version used: the launcher
 * applies it with the run's first lambdas, whose bootstrap costs 15–20 ms of every run, one
 * that renders nothing included; and the JDK's factory bootstraps lambdas again (its
 * {@code loadLibrary} calls). The second way costs 3–5 ms and no lambda. Nor the platform
 * MBean server (the public way): it starts the JMX machinery, tens of milliseconds more.
 *
 * <p>From JDK 23 on, {@code Unsafe}'s memory access methods warn on standard error when first
 * used (JEP 471, 498), so there only the first way is tried. Whatever fails, {@link #execute}
 * returns null and nothing changes but speed.
 */
final class DiagnosticCommand {
    private static final String IMPL = "com.sun.management.internal.DiagnosticCommandImpl";
    /** The last feature release whose {@code sun.misc.Unsafe} memory access is silent. */
    private static final int LAST_SILENT_UNSAFE = 22;

    private DiagnosticCommand() {}

    /** Runs {@code command} (as jcmd would) and returns the JVM's answer, or null where the command cannot be reached. */
    static String execute(String command) {
        try {
            Class<?> impl = Class.forName(IMPL);
            Method execute = impl.getDeclaredMethod("executeDiagnosticCommand", String.class);
            Object instance = opened(impl) ? viaFactory(impl, execute) : viaUnsafe(impl, execute);
            return instance == null ? null : String.valueOf(execute.invoke(instance, command));
        } catch (Exception | LinkageError e) {
            return null;
        }
    }

    /**
     * Whether the command's package is opened to rt. Asked, not tried: a refused
     * {@code setAccessible} builds its message with a stream, the run's first lambda.
     */
    private static boolean opened(Class<?> impl) {
        return impl.getModule().isOpen(impl.getPackageName(), DiagnosticCommand.class.getModule());
    }

    /** The JDK's own instance (the factory loads the command's native library). */
    private static Object viaFactory(Class<?> impl, Method execute) throws ReflectiveOperationException {
        execute.setAccessible(true);
        Class.forName("com.sun.management.internal.PlatformMBeanProviderImpl"); // its initialiser loads libmanagement_ext
        Method get = impl.getDeclaredMethod("getDiagnosticCommandMBean");
        get.setAccessible(true);
        return get.invoke(null);
    }

    /** An instance reached through {@code sun.misc.Unsafe}, or null on a JDK where that would warn. */
    private static Object viaUnsafe(Class<?> impl, Method execute) throws ReflectiveOperationException {
        if (featureRelease() > LAST_SILENT_UNSAFE) return null;
        Field f = sun.misc.Unsafe.class.getDeclaredField("theUnsafe");
        f.setAccessible(true); // jdk.unsupported opens sun.misc
        sun.misc.Unsafe unsafe = (sun.misc.Unsafe) f.get(null);
        long override = overrideOffset(unsafe);
        Method loadLibrary = Class.forName("jdk.internal.loader.BootLoader").getDeclaredMethod("loadLibrary", String.class);
        unsafe.putBoolean(loadLibrary, override, true);
        unsafe.putBoolean(execute, override, true);
        loadLibrary.invoke(null, "management_ext"); // where the native method lives, loaded for the boot loader as the JDK does
        return unsafe.allocateInstance(impl);
    }

    /**
     * Where {@code AccessibleObject}'s {@code override} flag (what {@code setAccessible(true)}
     * sets) lies in a {@code Method}: the one byte in which two copies of one method differ
     * after one of them is made accessible the ordinary way. Checked before it is used: there
     * must be exactly one such byte, 1 against 0, and setting it in a third copy must make
     * that copy report itself accessible; else nothing is written anywhere.
     */
    @SuppressWarnings("deprecation") // isAccessible() reads the override flag itself: the check wanted
    private static long overrideOffset(sun.misc.Unsafe unsafe) throws ReflectiveOperationException {
        Method a = DiagnosticCommand.class.getDeclaredMethod("featureRelease"), b = DiagnosticCommand.class.getDeclaredMethod("featureRelease");
        a.setAccessible(true);
        long found = -1;
        for (long offset = 8; offset < 64; offset++) {
            byte x = unsafe.getByte(a, offset), y = unsafe.getByte(b, offset);
            if (x == y) continue;
            if (found >= 0 || x != 1 || y != 0) throw new NoSuchFieldException("AccessibleObject.override: not one flag byte");
            found = offset;
        }
        if (found < 0) throw new NoSuchFieldException("AccessibleObject.override");
        Method c = DiagnosticCommand.class.getDeclaredMethod("featureRelease");
        unsafe.putBoolean(c, found, true);
        if (!c.isAccessible()) throw new NoSuchFieldException("AccessibleObject.override: not where it seemed");
        return found;
    }

    static int featureRelease() {
        String v = System.getProperty("java.specification.version"); // "17"; "1.8" before 9
        try {
            return Integer.parseInt(v);
        } catch (NumberFormatException e) {
            return Integer.MAX_VALUE; // unknown: take no risk
        }
    }
}
