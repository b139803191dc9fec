/* SPDX-License-Identifier: MIT */
/*
 * robust_help.c - see robust_help.h.
 */
#include "robust_help.h"

#include "harness.h"
#include "irisgl.h"
#include "glfix.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

void rb_blank(void)
{
    cpack(0);
    clear();
    zclear();
    cpack(0xffffffff);
}
int rb_any_child_failed;

void rb_run_in_child(const char *name, test_fn fn)
{
    int status = 0;
    pid_t pid;
    fflush(stdout);
    pid = fork();
    if (pid == 0) {
        alarm(WATCHDOG_SECONDS);
        test_run(name, fn);
        fflush(stdout);
        _exit(test_finish() ? 10 : 0);
    }
    if (pid < 0 || waitpid(pid, &status, 0) != pid) {
        printf("not ok - %s (could not run a child process)\n", name);
        rb_any_child_failed = 1;
        return;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return;
    rb_any_child_failed = 1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 10)
        return;
    if (WIFSIGNALED(status))
        printf("not ok - %s (killed by signal %d%s)\n", name, WTERMSIG(status),
               WTERMSIG(status) == SIGALRM ? ": did not return within the "
               "watchdog's 10 s" : "");
    else
        printf("not ok - %s (exit status %d)\n", name, WEXITSTATUS(status));
    fflush(stdout);
}
