package rt.render;

/** Runs a render's jobs in parallel: the first on the calling thread, each other on a thread of its own. */
final class Workers {
    private Workers() {}

    /** Runs every job and waits for all of them; false if the caller was interrupted while waiting. */
    static boolean run(Runnable[] jobs, String name) {
        Thread[] threads = new Thread[jobs.length];
        for (int w = 1; w < jobs.length; w++) {
            threads[w] = new Thread(jobs[w], name.concat(String.valueOf(w)));
            threads[w].start();
        }
        if (jobs.length > 0) jobs[0].run();
        for (int w = 1; w < jobs.length; w++) {
            try {
                threads[w].join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return false;
            }
        }
        return true;
    }
}
