package org.robograph.agent.control;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;

class FaceTargetTest {
    @Test
    void facesTheNearestPerson() {
        var aim = FaceTarget.aim(List.of(new FaceTarget.Person("far", 0.1, 4), new FaceTarget.Person("near", Math.PI / 4, 2)));
        assertThat(aim).get().satisfies(a -> {
            assertThat(a.person().name()).isEqualTo("near");
            assertThat(a.panDegrees()).isCloseTo(45, within(1e-9));
        });
    }

    @Test
    void panIsLimited() {
        assertThat(FaceTarget.aim(List.of(new FaceTarget.Person("behind", Math.toRadians(-170), 1)))).get()
                .satisfies(a -> assertThat(a.panDegrees()).isEqualTo(-150));
    }

    @Test
    void nobodyNoAim() {
        assertThat(FaceTarget.aim(List.of())).isEmpty();
    }

    @Test
    void speechTakesLongerForLongerTexts() {
        assertThat(SpeechModule.duration("Here it is.")).isLessThan(SpeechModule.duration("This is the robot exhibition stand number four."));
        assertThat(SpeechModule.duration("")).isEqualTo(0.5);
    }
}
