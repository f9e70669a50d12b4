// Wall time still needed to reach endTime, at the rate of the run so far
{
    const scalar simulated = runTime.value() - runTime.startTime().value();
    if (simulated > 0)
    {
        const scalar remaining =
            runTime.elapsedClockTime()*(runTime.endTime().value() - runTime.value())
           /simulated;
        Info<< "Estimated time to end = " << label(remaining) << " s"
            << nl << endl;
    }
}
