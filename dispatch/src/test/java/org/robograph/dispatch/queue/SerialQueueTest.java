package org.robograph.dispatch.queue;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class SerialQueueTest {

    @Test
    void firstTaskStartsAndEqualPriorityQueuesInArrivalOrder() {
        SerialQueue<String> q = new SerialQueue<>();
        assertThat(q.submit("a", 0)).isInstanceOf(SerialQueue.Admission.Start.class);
        assertThat(q.submit("b", 0)).isEqualTo(new SerialQueue.Admission.Queued<String>(1));
        assertThat(q.submit("c", 1)).isEqualTo(new SerialQueue.Admission.Preempt<String>("a"));
        assertThat(q.submit("d", 0)).isEqualTo(new SerialQueue.Admission.Queued<String>(2));
        assertThat(q.queued()).containsExactly("b", "d");
    }

    @Test
    void higherPriorityQueuesAheadOfEarlierArrivals() {
        SerialQueue<String> q = new SerialQueue<>();
        q.submit("run", 5);
        q.submit("low", 0);
        assertThat(q.submit("mid", 2)).isEqualTo(new SerialQueue.Admission.Queued<String>(1));
        assertThat(q.release("run")).contains(new SerialQueue.Next.Start<>("mid"));
    }

    @Test
    void equalPriorityDoesNotPreempt() {
        SerialQueue<String> q = new SerialQueue<>();
        q.submit("a", 3);
        assertThat(q.submit("b", 3)).isInstanceOf(SerialQueue.Admission.Queued.class);
    }

    @Test
    void onATieSuspendedResumesBeforeQueuedMostRecentlySuspendedFirst() {
        SerialQueue<String> q = new SerialQueue<>();
        q.restoreSuspended("older", 1);
        q.restoreSuspended("newer", 1);
        q.restoreQueued("queued", 1);
        q.restoreRunning("run", 9);
        assertThat(q.suspended()).containsExactly("newer", "older");
        assertThat(q.release("run")).contains(new SerialQueue.Next.Resume<>("newer"));
        assertThat(q.release("newer")).contains(new SerialQueue.Next.Resume<>("older"));
        assertThat(q.release("older")).contains(new SerialQueue.Next.Start<>("queued"));
        assertThat(q.release("queued")).isEmpty();
    }

    @Test
    void higherQueuedBeatsLowerSuspended() {
        SerialQueue<String> q = new SerialQueue<>();
        q.submit("low", 0);
        q.submit("high", 5);
        q.submit("mid", 2);
        assertThat(q.release("high")).contains(new SerialQueue.Next.Start<>("mid"));
        assertThat(q.release("mid")).contains(new SerialQueue.Next.Resume<>("low"));
    }

    @Test
    void removedTasksNeverGetTheSlot() {
        SerialQueue<String> q = new SerialQueue<>();
        q.submit("a", 0);
        q.submit("b", 0);
        assertThat(q.remove("b")).isTrue();
        assertThat(q.release("a")).isEmpty();
    }
}
