<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" name="unittest.suite.TestSuite" tests="1" time="17.673"><testcase classname="rostest.runner.RosTest" name="testmdp_completes_lap" time="17.6733" /><system-out>&lt;![CDATA[
[ROSTEST]setup[/work/main/.ws/src/prismbot/test/rostest/zz_broken_lap.test] run_id[25820954-f779-11f1-a419-02fc00000001] starting
[ROSTEST]setup[/work/main/.ws/src/prismbot/test/rostest/zz_broken_lap.test] run_id[25820954-f779-11f1-a419-02fc00000001] done
[ROSTEST]Running test [mdp_completes_lap]
[ROSTEST]running test mdp_completes_lap
[ROSTEST]test [mdp_completes_lap] finished
[ROSTEST]test [mdp_completes_lap] results are in [/root/.ros/test_results/prismbot/rosunit-mdp_completes_lap.xml]
[ROSTEST]test [mdp_completes_lap] results summary: 0 errors, 0 failures, 0 tests
[ROSTEST][ROSTEST] test [mdp_completes_lap] done
[ROSTEST]tearDown[/work/main/.ws/src/prismbot/test/rostest/zz_broken_lap.test]
[ROSTEST]rostest teardown /work/main/.ws/src/prismbot/test/rostest/zz_broken_lap.test complete
]]&gt;</system-out><system-err>&lt;![CDATA[
&amp;#x001B;[31m================================================================================REQUIRED process [prismbot/controller-3] has died!
]]&gt;</system-err></testsuite>
