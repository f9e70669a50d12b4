/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline bool Foam::demWalls::near
(
    const element& e,
    const vector& x,
    const scalar reach,
    vector& wallPoint,
    vector& wallNormal,
    bool& interior
) const
{
    interior = true;

    switch (e.type)
    {
        case elementType::plane:
        {
            const vector d(x - e.p0);
            const scalar dist = d & e.p1;
            if (dist >= reach)
            {
                return false;
            }
            const vector lateral(d - dist*e.p1);
            // Unbounded planes have radius VGREAT: do not square it
            if (e.radius < ROOTVGREAT && magSqr(lateral) > sqr(e.radius))
            {
                return false;
            }
            wallPoint = x - dist*e.p1;
            wallNormal = e.p1;
            return true;
        }

        case elementType::tube:
        {
            const vector d(x - e.p0);
            const scalar s = d & e.p1;
            if (s < e.sMin || s > e.sMax)
            {
                return false;
            }
            const vector radial(d - s*e.p1);
            const scalar rho = mag(radial);
            const scalar dist = mag(e.radius - rho);
            if (dist >= reach || rho < VSMALL)
            {
                return false;
            }
            const vector er(radial/rho);
            wallPoint = e.p0 + s*e.p1 + e.radius*er;
            // Inside: normal towards the axis; outside: away from it
            wallNormal = (rho < e.radius) ? -er : er;
            return true;
        }

        case elementType::triangle:
        {
            const vector q(closestPointOnTriangle(x, e.p0, e.p1, e.p2));
            const vector d(x - q);
            const scalar dist = mag(d);
            if (dist >= reach || dist < VSMALL)
            {
                return false;
            }
            wallPoint = q;
            wallNormal = d/dist;
            const vector n((e.p1 - e.p0) ^ (e.p2 - e.p0));
            interior = mag(wallNormal & n) > (1 - 1e-9)*mag(n);
            return true;
        }
    }

    return false;
}


// ************************************************************************* //
