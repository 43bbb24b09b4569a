package rt.cli;

import java.nio.file.Files;
import java.nio.file.Path;

/** Whether a standard stream is a terminal. Java has no isatty; on Linux /proc tells. */
final class Terminal {
    private Terminal() {}

    static boolean isTerminal(int fd) {
        try {
            String target = Files.readSymbolicLink(Path.of("/proc/self/fd/".concat(Integer.toString(fd))) /* concat(): no invokedynamic bootstrap at start-up */).toString();
            return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty") || target.equals("/dev/console");
        } catch (Exception | Error e) {
            // no /proc (not Linux): System.console() is non-null only when stdin and stdout both are
            return System.console() != null;
        }
    }
}
